"""The docs' findings blocks, on small datasets whose answer is known."""

import numpy as np
import pytest
import xarray as xr

from elastogranular import findings, findings_side


def _repose(angles):
    mus = np.array([0.1, 0.3])
    a = np.array(angles, float)
    return xr.Dataset({"repose_angle": (("mu", "seed"), a),
                       "status": (("mu", "seed"), np.where(np.isfinite(a), "ok", "ok")),
                       "arctan_mu": ("mu", np.degrees(np.arctan(mus)))},
                      coords={"mu": mus, "seed": [1, 2, 3]})


def test_the_repose_table_gives_the_t_interval_over_piles():
    ds = _repose([[np.nan, np.nan, np.nan], [29.0, 30.0, 31.0]])
    rows = findings_side.repose_table(ds).splitlines()
    assert "no flank to fit" in rows[2]
    # mean 30, sd 1, n 3: t(0.95, 2) = 2.920, half-width 2.920 / sqrt(3) = 1.686
    assert "30.0 [28.3, 31.7]" in rows[3] and "16.7" in rows[3]


def test_seed_brackets_say_where_a_seed_is_censored():
    c = xr.Dataset({"S_c_escape_seed_lo_over_d": ("seed", [1.5, np.nan, 2.0, np.nan]),
                    "S_c_escape_seed_hi_over_d": ("seed", [1.75, 0.5, np.nan, np.nan])},
                   coords={"seed": [1, 2, 3, 4]})
    assert findings._brackets(c, "S_c_escape") == "1.5–1.75, < 0.5, > 2"


def test_the_shard_table_sums_what_each_shards_files_record():
    h = xr.Dataset({"cpu_seconds": (("mu", "S_i"), [[100.0, np.nan], [50.0, 30.0]]),
                    "pour_cpu_seconds": (("mu", "S_i"), [[10.0, 10.0], [20.0, 20.0]])})
    rows = [{"shard": "a", "study": "main", "mu": [0.3], "B": [], "seeds": [1, 2, 3],
             "more_seeds": [], "status": "merged", "planned_cpu_s": 7200.0},
            {"shard": "b", "study": "main", "mu": [0.5], "B": [], "seeds": [], "more_seeds": [],
             "status": "planned", "planned_cpu_s": None}]
    text = findings.shard_table(rows, {"a": h})
    # 3 columns, 180 CPU-s of columns and 30 of pours (each pour once): 210 s
    assert "| `a` | main | μ 0.3 | 1–3 | merged | 3 | 0.06 | 2.00 |" in text
    assert "| `b` | main | μ 0.5 | the block's | planned | – | – | – |" in text
    assert text.rstrip().endswith("| all | | | | | 3 | 0.06 | |")


def _compression(speed, peaks):
    n = len(peaks)
    return xr.Dataset({"mu": ("run", [0.3] * n), "S_i": ("run", [0.8, 1.5][:n]),
                       "seed": ("run", [1] * n), "rigid": ("run", [0] * n),
                       "plate_speed": ("run", [speed] * n), "H_f_over_H_i": ("run", [0.97] * n),
                       "peak_is_bound": ("run", [1, 0][:n]),
                       "peak_stress": ("run", peaks), "strain_at_peak": ("run", [0.15] * n),
                       "grains_escaped": ("run", [20, 33][:n])},
                      coords={"run": [f"r{k}" for k in range(n)]})


def test_the_rate_check_sets_each_column_beside_its_twin():
    text = findings_side.rate_check_table(_compression(0.005, [1.33e5]),
                                          _compression(0.01, [1.49e5, 3.6e3]))
    rows = [r for r in text.splitlines() if r.startswith("| 0.3")]
    assert rows == ["| 0.3 | 0.8 | 1 | 0.005 | 0.970 | ≥ 133 | 0.150 | 20 |",
                    "| 0.3 | 0.8 | 1 | 0.01 | 0.970 | ≥ 149 | 0.150 | 20 |"]


@pytest.mark.parametrize("lo, hi, kind, cell", [
    (1.5, 1.75, "bracket", "1.5–1.75"), (np.nan, 0.5, "all_fall", "< 0.5"),
    (4.0, np.nan, "all_stand", "> 4"), (np.nan, np.nan, "not run", "–")])
def test_an_accuracy_bracket_reads_as_its_kind(lo, hi, kind, cell):
    assert findings_side._bracket(lo, hi, kind) == cell


def test_the_gap_to_the_theory_at_the_measured_alpha_is_conservative():
    c = xr.Dataset({"S_c_escape_over_d": 1.5, "S_c_escape_lo_over_d": 1.4,
                    "S_c_escape_hi_over_d": 1.6, "theory_S_c_at_alpha_measured_lo_over_d": 1.7,
                    "theory_S_c_at_alpha_measured_hi_over_d": 2.1})
    # S_c - theory: 1.5 - 1.9; ends 1.4 - 2.1 and 1.6 - 1.7
    assert findings._gap(c, 1.9) == "; S_c by escape minus it: -0.40 [-0.70, -0.10] d"
    c["S_c_escape_lo_over_d"] = np.nan  # no interval: no gap quoted
    assert findings._gap(c, 1.9) == ""


def test_the_lift_protocol_tables_say_what_the_benchmark_wrote():
    from elastogranular import findings_lift

    col = {"status": "ok", "H_f_over_H_i": 0.9, "kept": 0.95, "cpu_s": 10.0}
    b = {"reference": "lift0.02", "gamma": 0.9, "keep": 0.9,
         "columns": [{"mu": 0.3, "B": 0.166, "S_i": 1.5, "seed": 1,
                      "lift0.02": col, "qs1": {**col, "H_f_over_H_i": 0.85},
                      "lift0.2": None}],
         "summary": [
             {"protocol": "qs1", "settings": {"lift_stage": 1.0, "fate_stop": True},
              "columns": 4, "paired_with_reference": 4, "same_outcome_by_height": 3,
              "same_outcome_by_escape": 4, "mean_dH_f_over_H_i": -0.012,
              "dH_f_over_H_i_interval": [-0.11, 0.086], "mean_dkept": None,
              "dkept_interval": [float("nan"), float("nan")], "cpu_s_median": 87.0,
              "cpu_ratio_to_lift0.2": 3.48},
             {"protocol": "lift0.02", "settings": {"lift_speed": 0.02}, "columns": 6,
              "paired_with_reference": 6, "same_outcome_by_height": 6,
              "same_outcome_by_escape": 6, "mean_dH_f_over_H_i": 0.0,
              "dH_f_over_H_i_interval": [0.0, 0.0], "mean_dkept": 0.0,
              "dkept_interval": [0.0, 0.0], "cpu_s_median": 201.0,
              "cpu_ratio_to_lift0.2": 6.67}]}
    table = findings_lift.protocol_summary(b)
    row = next(r for r in table.splitlines() if r.startswith("| `qs1`"))
    assert "| lift_stage 1, fate_stop | 4 | 3/4, 4/4 | -0.012 [-0.110, +0.086] | – | 87 | 3.48× |" \
        in row
    assert "`lift0.02` |" not in table and "6 columns, median 201 CPU-s" in table
    cols = findings_lift.protocol_columns(b)
    assert "| 0.3 | 1.5 | 1 | 0.850 \\| 0.950 | 0.900 \\| 0.950 |\n" in cols


def test_the_protocol_s_c_table_gives_values_intervals_and_bounds_as_written():
    from elastogranular import findings_lift

    nan = float("nan")
    est = {"S_c": 1.41, "lo": 1.22, "hi": 1.63, "bound": "", "bound_value": nan}
    rows = [{"mu": 0.55, "protocol": "lift0.02", "criterion": "height", "threshold": 0.9,
             "columns": 20, **est},
            {"mu": 0.55, "protocol": "qs1", "criterion": "escape", "threshold": 0.9,
             "columns": 20, "S_c": nan, "lo": nan, "hi": nan,
             "bound": "<", "bound_value": 1.5,
             "dS_c": {"S_c": -0.04, "lo": -0.21, "hi": 0.12, "bound": "", "bound_value": nan}}]
    b = {"reference": "lift0.02", "level": 0.9, "s_c": rows,
         "summary": [{"protocol": "qs1", "cpu_ratio_to_lift0.2": 2.9},
                     {"protocol": "lift0.02", "cpu_ratio_to_lift0.2": 6.5}]}
    t = findings_lift.s_c_table([("μ = 0.55", b)])
    assert ("| μ = 0.55 | height, γ = 0.9 | `lift0.02` (ref) | 1.41 [1.22, 1.63] | – | 20 "
            "| 6.50× |") in t
    assert ("| μ = 0.55 | escape, keep = 0.9 | `qs1` | < 1.50 | -0.04 [-0.21, +0.12] | 20 "
            "| 2.90× |") in t
    assert "90 % profile-likelihood interval" in t
    assert "the paired difference's in the table below" in t


def test_the_profile_table_gives_each_phase_and_section_beside_the_base():
    from elastogranular import findings_lift

    def row(name, loop, pair, h=0.95):
        return {"variant": name, "cpu_s": loop, "loop_s": loop, "H_f_over_H_i": h,
                "phases": {"relax": 1.0, "lift": loop - 3.0, "settle": 2.0},
                "sections": {"Pair": pair, "Modify": loop - pair, "Output": 0.0}}
    t = findings_lift.profile_table({"rows": [row("base", 10.0, 6.0),
                                              row("cheaper", 8.0, 6.0, 0.96)]})
    assert "| relax | lift | settle [s] | Pair | Modify [% of loop] |" in t
    assert "Output" not in t  # a section under 0.5 % of the loop is left out
    assert "| cheaper | 8.0 | 8.0 (0.80) | 0.9600 | 1.0 | 5.0 | 2.0 | 75 | 25 |" in t


def test_the_protocol_cost_estimate_scales_each_study_by_the_measured_ratio():
    from elastogranular import findings_lift

    b = {"summary": [{"protocol": "qs1", "cpu_ratio_to_lift0.2": 2.5,
                      "cpu_paired_with_lift0.2": 12},
                     {"protocol": "authors", "cpu_ratio_to_lift0.2": 0.5}]}
    t = findings_lift.protocol_cost_estimate(2.0, 30.0, b)
    assert ("`qs1`: 2.50× the 0.2 m/s lift's CPU (12 columns paired with a 0.2 m/s lift on "
            "one machine): the default study's 2.00 core-hours would be about 5.0, the paper "
            "study's estimated 30 about 75.") in t
    assert "`authors`: 0.50×" in t and "about 1.0, the paper study's estimated 30 about 15" in t
    o = {"summary": [{"protocol": "qs1", "cpu_ratio_to_lift0.2": 3.0,
                      "cpu_paired_with_lift0.2": 9}]}
    t = findings_lift.protocol_cost_estimate(2.0, 30.0, b, others=[("line two", o)])
    assert t.rstrip().endswith("Measured on line two: `qs1` 3.00× (9 columns paired).")

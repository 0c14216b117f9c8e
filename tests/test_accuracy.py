"""The accuracy-cost study's scoring: variants, plan, Pareto front, S_c crossing, errors
against the reference, early stop, the README table. Synthetic runs with known answers."""

import numpy as np
import pytest

from elastogranular import accuracy, params

CFG = {
    "cases": [{"mu": 0.3, "B": 0.166, "S_i": s} for s in (0.6, 1.0, 1.5, 3.0)]
    + [{"mu": 0.55, "B": 0.166, "S_i": 1.25}],
    "critical_line": {"mu": 0.3, "B": 0.166},
    "presets": ["reference", "standard", "fast"],
    "reference": "reference",
    "base": "standard",
    "knobs": {"lift_speed": [0.02, 0.2], "settle_early_stop": [False], "seeds": [3]},
    "scene": {"R_mold": 0.025, "H_i": 0.06},
}


def test_variants_move_one_knob_and_skip_the_base_value():
    ids = [v["id"] for v in accuracy.variants(CFG)]
    # lift_speed 0.2 is standard's own value: not a separate variant
    assert ids == ["reference", "standard", "fast", "standard+lift_speed_0.02",
                   "standard+settle_early_stop_0", "standard+seeds_3"]


@pytest.mark.parametrize("edit, needle", [
    (lambda c: c["knobs"].update(warp=[1]), "accuracy_cost.knobs.warp"),
    (lambda c: c["knobs"].update(lift_speed=[50.0]), "lift_speed = 50.0 is out of range"),
    (lambda c: c["knobs"].update(seeds=[1]), "accuracy_cost.knobs.seeds"),
    (lambda c: c.update(reference="fast", presets=["standard"]), "accuracy_cost.reference"),
    (lambda c: c.update(base="exact"), "preset = 'exact' is unknown"),
])
def test_bad_study_config_names_the_key(edit, needle):
    cfg = {**CFG, "knobs": dict(CFG["knobs"])}
    edit(cfg)
    with pytest.raises(params.ParameterError, match=needle.replace("(", r"\(")):
        accuracy.variants(cfg)


def test_plan_shares_the_base_runs_with_the_seeds_variant():
    rows = accuracy.plan(CFG, scene={"rho_g": 1000.0})
    sims = {(r["sim"], r["seed"]) for r in rows}
    assert ("standard", 3) in sims and not any(s.endswith("seeds_3") for s, _ in sims)
    # 5 cases x (3 presets + 2 knobs) at seed 1, and seeds 2, 3 of the base
    assert len(rows) == 5 * 5 + 5 * 2
    r = next(r for r in rows if r["sim"] == "standard+lift_speed_0.02")
    assert r["blocks"] == {"preset": "standard", "numerics": {"lift_speed": 0.02},
                           "scene": {"rho_g": 1000.0, "R_mold": 0.025, "H_i": 0.06}}
    assert all(r["size"] == "reduced" for r in rows)


def test_pareto_front():
    cost = [100, 10, 12, 1, 1, 5]
    err = [0.0, 0.01, 0.005, 0.2, 0.3, 0.01]
    assert accuracy.pareto(cost, err).tolist() == [True, False, True, True, False, True]
    assert accuracy.pareto([1, np.nan], [np.nan, 0.1]).tolist() == [False, False]


def test_crossing_interpolates_between_standing_and_collapsed():
    # means: 0.98 at 1.0 (stands), 0.50 at 1.5 -> gamma 0.9 crossed at 1.0 + 0.5*0.08/0.48
    r = accuracy.crossing([0.6, 1.0, 1.0, 1.5, 1.5, 3.0], [0.99, 0.97, 0.99, 0.4, 0.6, 0.5])
    assert r["S_c_over_d"] == pytest.approx(1.0 + 0.5 * 0.08 / 0.48)
    assert r["bracket"] == (1.0, 1.5)
    assert np.isnan(accuracy.crossing([1, 2], [0.5, 0.4])["S_c_over_d"])
    assert "every" in accuracy.crossing([1, 2], [0.95, 0.99])["reason"]


def _synthetic_read(offsets, cost_factor, steps_factor, standing_S=1.0):
    """Runs whose H_f/H_i is a known profile (S_c = 1.2 d at mu 0.3) plus each variant's
    injected offset; seeds add +-0.01 around the mean."""
    def read(size, sim, run_id):
        S = float(run_id.split("_S")[1].split("_")[0])
        seed = int(run_id.rsplit("_s", 1)[1])
        base = 0.98 if S <= standing_S else 0.98 - 0.8 * (S - 1.0)
        base = max(base, 0.4)
        jitter = {1: 0.0, 2: 0.01, 3: -0.01}[seed]
        return {"H_f_over_H_i": base + offsets.get(sim, 0.0) + jitter, "status": "ok",
                "core_seconds": 100.0 * cost_factor.get(sim, 1.0),
                "steps": 1e5 * steps_factor.get(sim, 1.0), "H_i_over_d": 0.06 / 0.0115,
                "lammps_version": "22 Jul 2025"}
    return read


def test_score_recovers_injected_errors_costs_and_early_stop():
    offsets = {"standard": 0.01, "fast": -0.05, "standard+lift_speed_0.02": 0.002,
               "standard+settle_early_stop_0": 0.01}
    cost = {"reference": 100.0, "standard": 2.0, "fast": 0.5,
            "standard+lift_speed_0.02": 10.0, "standard+settle_early_stop_0": 3.0}
    steps = {"reference": 80.0, "standard": 1.0, "standard+settle_early_stop_0": 2.0}
    ds = accuracy.score(CFG, _synthetic_read(offsets, cost, steps))
    assert ds.sizes == {"variant": 6, "case": 5}
    assert float(ds.worst_abs_error.sel(variant="reference")) == 0
    assert float(ds.worst_abs_error.sel(variant="fast")) == pytest.approx(0.05)
    assert float(ds.error.sel(variant="standard").max()) == pytest.approx(0.01)
    assert float(ds.cost_ratio.sel(variant="standard")) == pytest.approx(50.0)
    assert float(ds.cost_ratio.sel(variant="standard+seeds_3")) == pytest.approx(50 / 3)
    assert float(ds.steps_ratio.sel(variant="reference")) == 1
    # seed means: +0.01 and -0.01 cancel, so the seeds variant carries standard's offset
    assert float(ds.worst_abs_error.sel(variant="standard+seeds_3")) == pytest.approx(0.01)
    assert ds.seed_spread.values == pytest.approx(np.full(5, 0.01))
    assert float(ds.worst_error_over_spread.sel(variant="fast")) == pytest.approx(5.0)
    pareto = dict(zip(ds.variant.values, ds.pareto.values, strict=True))
    assert pareto["reference"] and pareto["standard"] and pareto["fast"]
    assert pareto["standard+lift_speed_0.02"]  # 0.002 error for 10x standard's cost
    assert not pareto["standard+settle_early_stop_0"]  # dearer than standard, no better
    # reference S_c: 1.0 + 0.5 * (0.98 - 0.9) / (0.98 - 0.58) = 1.1 on the 0.3 line
    assert float(ds.S_c_over_d.sel(variant="reference")) == pytest.approx(1.1)
    # standard: +0.01 everywhere -> (0.99-0.9)/0.4 -> 1.1125
    assert float(ds.S_c_shift.sel(variant="standard")) == pytest.approx(1.1125 / 1.1 - 1)
    assert ds.standing.values.tolist() == [1, 1, 0, 0, 0]
    assert ds.attrs["early_stop_step_saving_min"] == pytest.approx(0.5)
    assert ds.attrs["early_stop_max_rel_dH_f"] == pytest.approx(0.0)
    assert ds.H_f_over_H_i.attrs["units"] == "1" and ds.core_seconds.attrs["units"] == "s"


def test_a_failed_run_makes_the_worst_error_nan_not_small():
    base = _synthetic_read({}, {}, {})

    def read(size, sim, run_id):
        r = base(size, sim, run_id)
        if sim == "fast" and "S3.000" in run_id:
            r.update(status="failed: health check health_strain", H_f_over_H_i=np.nan)
        return r

    ds = accuracy.score(CFG, read)
    assert np.isnan(float(ds.worst_abs_error.sel(variant="fast")))
    assert not int(ds.pareto.sel(variant="fast"))
    assert "failed" in accuracy.table_markdown(ds)


def test_full_size_ranking_check():
    cfg = {**CFG, "full_size": {"scene": {}, "cases": [{"mu": 0.3, "B": 0.166, "S_i": 3.0}],
                                "variants": ["standard", "fast", "standard+lift_speed_0.02"]}}
    offsets = {"standard": 0.01, "fast": -0.05, "standard+lift_speed_0.02": 0.002}
    ds = accuracy.score(cfg, _synthetic_read(offsets, {}, {}))
    assert ds.full_error.dims == ("variant", "full_case")
    not_run = ds.full_error.sel(variant="standard+settle_early_stop_0")  # not run full size
    assert np.isnan(not_run.values).all()
    assert ds.attrs["full_size_rank_correlation"] == pytest.approx(1.0)


def test_table_and_splice():
    ds = accuracy.score(CFG, _synthetic_read({"fast": 0.05}, {"fast": 0.01}, {}))
    table = accuracy.table_markdown(ds)
    assert "| `fast` | 100.0× |" in table and "| 0.050 | 5.0 |" in table
    text = "intro\n<!-- accuracy-cost-table:start (generated) -->\nSTALE ROW\n" \
           "<!-- accuracy-cost-table:end -->\nrest\n"
    out = accuracy.splice(text, table)
    assert "STALE ROW" not in out and table in out and out.endswith("rest\n")
    assert accuracy.splice(out, table) == out  # idempotent
    with pytest.raises(ValueError, match="markers"):
        accuracy.splice("no markers here", table)


def test_reference_at_another_seed_gives_its_own_noise_floor():
    cfg = {**CFG, "reference_seeds": {"cases": [{"mu": 0.3, "B": 0.166, "S_i": 1.5}],
                                      "seed": 2}}
    rows = accuracy.plan(cfg)
    assert {(r["sim"], r["case"], r["seed"]) for r in rows if r["sim"] == "reference"
            and r["seed"] == 2} == {("reference", "mu0.300_B1.660e-01_S1.500", 2)}
    ds = accuracy.score(cfg, _synthetic_read({}, {}, {}))
    diff = ds["reference_seed_difference"]
    assert float(diff.sel(case="mu0.300_B1.660e-01_S1.500")) == pytest.approx(0.01)
    assert int(diff.notnull().sum()) == 1
    bad = {**cfg, "reference_seeds": {"cases": [{"mu": 0.2, "B": 0.166, "S_i": 1.5}],
                                      "seed": 2}}
    with pytest.raises(params.ParameterError, match="reference_seeds.cases"):
        accuracy.plan(bad)  # before any run, not at scoring
    with pytest.raises(params.ParameterError, match="reference_seeds.cases"):
        accuracy.score(bad, _synthetic_read({}, {}, {}))

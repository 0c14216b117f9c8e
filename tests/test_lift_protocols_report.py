"""benchmarks/lift_protocols.py's report: records carried from an earlier report, and CPU
compared only between runs of one machine."""

import importlib
import json
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"


@pytest.fixture(scope="module")
def lp():
    sys.path.insert(0, str(BENCH))
    try:
        yield importlib.import_module("lift_protocols")
    finally:
        sys.path.remove(str(BENCH))


def _rec(h, kept, cpu, steps, machine=None):
    r = {"status": "ok", "H_f_over_H_i": h, "kept": kept, "cpu_s": cpu,
         "simulated_s": 1.0, "steps": steps}
    return r if machine is None else {**r, "machine": machine}


def test_an_earlier_reports_columns_are_carried_and_named_by_their_machine(lp, tmp_path):
    rep = [{"columns": [{"mu": 0.3, "B": 0.166, "S_i": 1.5, "seed": 1,
                         "lift0.2": _rec(0.95, 0.93, 27.0, 100),
                         "qs1": _rec(0.93, 0.92, 80.0, 300, machine="m2"), "authors": None}]}]
    path = tmp_path / "earlier.json"
    path.write_text(json.dumps(rep))
    got = lp.carried(str(path))
    assert set(got) == {(0.3, 0.166, 1.5, 1, "lift0.2"), (0.3, 0.166, 1.5, 1, "qs1")}
    assert got[0.3, 0.166, 1.5, 1, "lift0.2"]["machine"] == "earlier"
    assert got[0.3, 0.166, 1.5, 1, "qs1"]["machine"] == "m2"
    assert got[0.3, 0.166, 1.5, 1, "qs1"]["cpu_s"] == 80.0
    assert lp.carried(None) == {}


def test_cpu_is_compared_only_between_runs_of_one_machine(lp):
    # two columns on a fast machine (qs1 costs 3x the 0.2 m/s lift there), one whose 0.2 m/s
    # lift ran on a machine 4x slower: pairing it would read qs1 as cheaper than it is
    rows = [{"mu": 0.3, "B": 0.166, "S_i": S, "seed": 1,
             "lift0.2": _rec(0.95, 0.95, 25.0 * (4 if S == 2.0 else 1), 100,
                             "slow" if S == 2.0 else "fast"),
             "qs1": _rec(0.95, 0.95, 75.0, 300, "fast")}
            for S in (1.0, 1.5, 2.0)]
    by = {s["protocol"]: s for s in lp.summary(rows, ["lift0.2", "qs1"], "lift0.2", 0.9, 0.9)}
    assert by["qs1"]["cpu_ratio_to_lift0.2"] == pytest.approx(3.0)
    assert by["qs1"]["cpu_paired_with_lift0.2"] == 2
    # the median is the majority machine's: the fast 0.2 m/s lifts, not the slow one
    assert by["lift0.2"]["cpu_machine"] == "fast" and by["lift0.2"]["cpu_s_median"] == 25.0
    assert by["lift0.2"]["columns"] == 3 and by["lift0.2"]["cpu_columns"] == 2


def test_the_study_budget_scales_the_replayed_cost_by_each_protocols_ratio():
    from elastogranular import findings_lift

    replay = [{"line": "results mu 0.3 B 0.166 J", "design": "staircase from the pilot, "
               "0.125 d steps (doubling)", "columns_per_seed": 5.0, "cpu_per_column_s": 72.0,
               "cpu_s": 36000.0, "seeds": 100, "switch_sd_d": 0.2},
              {"line": "results mu 0.3 B 0.166 J", "design": "today (default)",
               "columns_per_seed": 9.0, "cpu_per_column_s": 72.0, "cpu_s": 1.0, "seeds": 1,
               "switch_sd_d": 0.2}]
    # a seed costs 5 x 72 s = 0.1 core-h at 0.2 m/s, 0.3 at 3x; a share is 0.5 core-h
    text = findings_lift.study_budget(replay, {"0.3": ("0.3", {"lift0.2": 1.0, "qs1": 3.0})})
    rows = [r for r in text.splitlines() if r.startswith("| μ = 0.3")]
    assert len(rows) == 2  # the staircase row only, once a protocol
    cells = [[c.strip() for c in r.split("|")[1:-1]] for r in rows]
    assert cells[0][3] == "10.0 (100)" and cells[1][3] == "30.0 (100)"
    assert cells[0][4] == "5" and cells[1][4] == "1"
    half = 2.131847 * 0.2 / 5 ** 0.5  # t_0.95 at 4 degrees of freedom
    assert cells[0][5] == f"{half:.2f}" and cells[1][5] == "–"


def test_the_paired_coverage_table_has_a_cell_a_design_response_and_seed_count():
    from elastogranular import findings_lift

    rows = [{"design_name": "grid", "sd_shift_d": 0.0, "shift_d": 0.15, "seeds": n,
             "coverage": 0.9 + n / 1000, "half_width": float("nan") if n == 3 else 0.1,
             "mean_d": 1.55, "sd_d": 0.15, "studies": 1000, "level": 0.9} for n in (3, 5)]
    text = findings_lift.paired_coverage_table(rows)
    assert "| grid | 0 | 0.15 | 90.3 % (–) | 90.5 % (0.100) |" in text

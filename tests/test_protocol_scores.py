"""S_c of mold protocols on the same pours: synthetic columns with injected switch points."""

import numpy as np
import pytest

from elastogranular import protocol_scores


def _columns(shift_height: float, shift_escape: float, n_seeds: int = 8):
    rng = np.random.default_rng(3)
    x = rng.normal(1.6, 0.25, n_seeds)  # each pour's switch under the reference
    cols = []
    for s, xs in enumerate(x, start=1):
        for S in np.round(np.arange(0.8, 3.01, 0.1), 2):
            def col(xh, xe, cpu, S=S):
                return {"status": "ok", "H_f_over_H_i": 0.95 if S < xh else 0.5,
                        "kept": 0.97 if S < xe else 0.6, "cpu_s": cpu}
            cols.append({"mu": 0.3, "B": 0.166, "S_i": float(S), "seed": s,
                         "ref": col(xs, xs, 100.0),
                         "fast": col(xs + shift_height, xs + shift_escape, 30.0)})
    return cols, x


def test_each_protocols_s_c_and_its_paired_difference_recover_the_injected_shift():
    cols, x = _columns(0.3, -0.2)
    rows = protocol_scores.s_c_by_protocol(cols, ["fast", "ref"], "ref", 0.9, 0.9)
    by = {(r["protocol"], r["criterion"]): r for r in rows}
    assert set(by) == {(p, c) for p in ("fast", "ref") for c in ("height", "escape")}
    ref = by["ref", "height"]
    assert ref["lo"] < x.mean() < ref["hi"] and "dS_c" not in ref
    assert by["ref", "escape"]["S_c"] == pytest.approx(ref["S_c"])
    # paired: the pours' spread (0.25 d) cancels, leaving the 0.1 d brackets
    for crit, shift in (("height", 0.3), ("escape", -0.2)):
        d = by["fast", crit]["dS_c"]
        assert d["lo"] <= shift <= d["hi"] and abs(d["S_c"] - shift) < 0.06
        assert d["hi"] - d["lo"] < 0.2
        assert by["fast", crit]["S_c"] == pytest.approx(ref["S_c"] + shift, abs=0.08)
    assert by["fast", "height"]["columns"] == 184


def test_a_protocol_that_stands_everywhere_is_a_bound_not_a_value():
    cols, _ = _columns(5.0, 5.0)
    rows = protocol_scores.s_c_by_protocol(cols, ["fast"], "ref", 0.9, 0.9)
    r = next(r for r in rows if r["criterion"] == "height")
    assert np.isnan(r["S_c"]) and r["bound"] == ">" and r["bound_value"] <= 3.0
    assert r["dS_c"]["bound"] == ">" and np.isnan(r["dS_c"]["S_c"])

"""The two criteria S_c is read by, a line's own gamma and the reading of a line, on
synthetic heights with an injected S_c."""

import numpy as np
import pytest
from scipy import stats

from elastogranular import criteria, designs, reading, refine


def test_order_interval_has_its_coverage():
    for n, q in ((3, 0.1), (20, 0.1), (60, 0.1), (40, 0.5)):
        r, s = criteria.order_interval(n, q, 0.9)
        cov = 1.0
        if r is not None:
            cov -= stats.binom.cdf(r - 1, n, q)  # P(x_(r) > xi_q)
        if s is not None:
            cov -= stats.binom.sf(s - 1, n, q)  # P(x_(s) < xi_q)
        assert cov >= 0.9
    assert criteria.order_interval(3, 0.1, 0.9) == (None, 2)


def test_line_gamma_reads_the_plateau_quantile():
    rng = np.random.default_rng(0)
    S = np.repeat([0.5, 0.75, 2.0], 60)
    ratio = np.concatenate([rng.uniform(0.9, 1.0, 120), rng.uniform(0.3, 0.6, 60)])
    g = criteria.line_gamma(S, ratio, S_ref=1.5, plateau_fraction=0.6, quantile=0.1)
    assert g["n_plateau"] == 120 and g["S_plateau_max"] == 0.75
    assert g["gamma"] == pytest.approx(0.91, abs=0.01)
    assert g["lo"] <= 0.91 <= g["hi"]
    assert np.isnan(criteria.line_gamma(S, ratio, S_ref=np.nan)["gamma"])


def test_disagreements_are_named():
    ratio = np.array([0.87, 0.85, 0.95, 0.95, 0.5, np.nan])
    kept = np.array([0.99, 0.93, 0.80, 0.99, 0.5, 0.99])
    why = criteria.disagreement(ratio, kept, gamma=0.9, keep=0.9)
    assert list(why) == ["settled", "lost cap", "bulged", "", "", ""]


def _line(truth, sd, n_seeds, settle, rng):
    """A line's runs, bracketed by bisection on the escape outcome: a seed's column keeps
    99.5 % of its grains below its switch point (60 % above) and settles to ``settle``."""
    design = designs.Design("t", (0.5, 1.0, 1.5, 2.0, 2.5), 0.1, 4)
    S, ratio, kept, seed = [], [], [], []
    for k, x in enumerate(rng.normal(truth, sd, n_seeds)):
        for s in _sampled(x, design):
            stand = s < x
            S.append(s)
            seed.append(k)
            kept.append(0.995 if stand else 0.6)
            ratio.append(settle + rng.uniform(-0.01, 0.01) if stand else 0.5)
    return (np.array(a, float) for a in (S, ratio, kept, seed))


def _sampled(x, design):
    S = list(design.start_grid())
    rounds = 0
    while True:
        nxt, _, _ = refine.chain_step(S, [1.0 if s < x else 0.0 for s in S], ["ok"] * len(S),
                                      [""] * len(S), 0.5, design.tolerance, rounds,
                                      design.max_rounds)
        if nxt is None:
            return S
        S.append(nxt)
        rounds += 1


def test_a_line_settling_below_the_fixed_gamma_is_read_at_its_own():
    """Standing columns settle to 0.88 H_i (keeping their grains): the fixed gamma 0.9
    reads every one as collapsed, the plateau gamma and escape find the injected S_c."""
    S, ratio, kept, seed = _line(1.4, 0.15, 30, 0.88, np.random.default_rng(1))
    r = reading.read_line(S, ratio, kept, seed, gamma=0.9)
    assert r["gamma"]["source"] == "plateau"
    assert 0.86 <= r["gamma"]["value"] <= 0.88
    for p in ("S_c_mle", "S_c_escape"):
        assert r[p]["lo"] <= 1.4 <= r[p]["hi"], (p, r[p])
    assert r["S_c_mle_fixed_gamma"]["bound"] == "<"
    # at its own gamma only the plateau's lowest tenth reads as collapsed by height
    fixed = reading.read_line(S, ratio, kept, seed, gamma=0.9, rule="fixed")
    n_stand = int(np.sum(kept > 0.9))
    assert fixed["disagree"]["settled"] == n_stand
    assert r["disagree"]["settled"] < 0.25 * n_stand


def test_readings_become_dataset_variables():
    S, ratio, kept, seed = _line(1.2, 0.2, 5, 0.95, np.random.default_rng(2))
    lines = {(0, 0): reading.read_line(S, ratio, kept, seed)}
    out = reading.variables(lines, [0.3], [0.166], 0.9, 0.9, seeds=np.unique(seed))
    for p in reading.READINGS:
        assert out[f"{p}_over_d"][1].shape == (1, 1)
        assert out[f"{p}_lo_over_d"][2]["units"] == "1"
    assert np.isfinite(out["gamma_line"][1][0, 0])
    lo, hi = out["S_c_escape_seed_lo_over_d"][1], out["S_c_escape_seed_hi_over_d"][1]
    assert lo.shape == (1, 1, 5) and np.all(lo <= hi)


def test_a_paired_difference_cancels_the_packings_spread():
    """Two readings of the same 12 packings, the second switching 0.3 d later on each: the
    paired difference is +0.3 d with an interval far narrower than the packings' spread."""
    rng = np.random.default_rng(4)
    x = rng.normal(1.4, 0.3, 12)
    design = designs.Design("t", (0.5, 1.0, 1.5, 2.0, 2.5, 3.0), 0.05, 6)
    a, b = (designs.study(x + shift, design) for shift in (0.3, 0.0))
    est = [{"seed_brackets": dict(enumerate(zip(st["lo"], st["hi"], strict=True)))}
           for st in (a, b)]
    d = reading.paired_difference(*est)
    assert d["lo"] <= 0.3 <= d["hi"] and d["hi"] - d["lo"] < 0.15

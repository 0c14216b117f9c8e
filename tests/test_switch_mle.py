"""The censored switch-point estimator: known limits, censoring, bounds, and its coverage
checked by simulation against studies bracketed the way the workflow brackets them."""

import numpy as np
import pytest
from scipy import stats

from elastogranular import designs, switch_mle

DEFAULT = designs.Design("default", (0.5, 1.0, 1.5, 2.0, 3.0, 4.0), 0.1, 4)


def test_exact_switch_points_give_the_t_interval():
    x = np.random.default_rng(3).normal(1.4, 0.3, 6)
    r = switch_mle.fit(x - 5e-4, x + 5e-4, 0.9, (0.5, 4.0))
    half = stats.t.ppf(0.95, 5) * x.std(ddof=1) / np.sqrt(6)
    assert r["S_c"] == pytest.approx(x.mean(), abs=2e-3)
    assert r["lo"] == pytest.approx(x.mean() - half, abs=3e-3)
    assert r["hi"] == pytest.approx(x.mean() + half, abs=3e-3)
    assert r["sigma"] == pytest.approx(x.std(ddof=0), rel=0.03)
    assert r["bound"] == ""


def test_censored_seeds_count_instead_of_being_dropped():
    # four seeds bracketed near 1.3 d, two that stand up to the largest spacing, 2.5 d
    lo = np.array([1.0, 1.25, 1.5, 1.125, 2.5, 2.5])
    hi = np.array([1.125, 1.375, 1.625, 1.25, np.inf, np.inf])
    both = switch_mle.fit(lo, hi, 0.9, (0.5, 2.5))
    dropped = switch_mle.fit(lo[:4], hi[:4], 0.9, (0.5, 2.5))
    assert both["n_censored"] == 2
    assert both["S_c"] > dropped["S_c"] + 0.1 or both["bound"] == ">"
    assert both["sigma"] > dropped["sigma"]


def test_an_interval_past_the_sampled_spacings_is_a_bound():
    # four of seven seeds stand at every spacing: the upper end is not in the data
    lo = np.array([1.5, 1.75, 2.0, 2.5, 2.5, 2.5, 2.5])
    hi = np.array([1.625, 1.875, 2.125] + [np.inf] * 4)
    r = switch_mle.fit(lo, hi, 0.9, (0.5, 2.5))
    assert r["bound"] == ">" and np.isnan(r["S_c"]) and "likelihood" not in r["reason"]
    assert 1.5 <= r["bound_value"] <= 2.5
    # six of seven: the likelihood bounds neither side; the sign test bounds the median
    r = switch_mle.fit([2.0] + [2.5] * 6, [2.25] + [np.inf] * 6, 0.9, (0.5, 2.5))
    assert r["bound"] == ">" and r["bound_value"] == 2.0 and "99.22 %" in r["reason"]


@pytest.mark.parametrize("side", ["<", ">"])
def test_a_line_censored_on_one_side_gets_the_sign_test_bound(side):
    n = 3
    lo = np.full(n, -np.inf) if side == "<" else np.full(n, 2.5)
    hi = np.full(n, 0.5) if side == "<" else np.full(n, np.inf)
    r = switch_mle.fit(lo, hi, 0.9, (0.5, 2.5))
    assert r["bound"] == side
    assert r["bound_value"] == (0.5 if side == "<" else 2.5)
    assert "87.5 %" in r["reason"] and "sign test" in r["reason"]


def test_one_seed_has_no_interval():
    r = switch_mle.fit([1.0], [1.25], 0.9)
    assert r["S_c"] == 1.125 and np.isnan(r["lo"]) and "one seed" in r["reason"]


def test_threshold_is_chi_square_in_the_large_sample_limit():
    assert switch_mle.threshold(10_000, 0.9) == pytest.approx(stats.chi2.ppf(0.9, 1), rel=1e-3)
    # at 3 seeds the t calibration asks for 1.8x the chi-square threshold
    assert switch_mle.threshold(3, 0.9) > 1.8 * stats.chi2.ppf(0.9, 1)


@pytest.mark.parametrize("n_seeds", [3, 5, 10, 20])
def test_the_90_percent_interval_covers_87_to_93_percent(n_seeds):
    """2000 synthetic studies a seed count: switch points N(1.5, 0.3) d, bracketed by the
    default study's design (start grid 0.5-4 d, bisection to 0.1 d, 4 rounds)."""
    r = designs.coverage(1.5, 0.3, n_seeds, DEFAULT, 2000, level=0.9, rng_seed=n_seeds)
    assert r["n_none"] <= 20
    assert 0.87 <= r["coverage"] <= 0.93, r


def test_seeds_for_a_half_width_follow_the_t_quantile():
    n = designs.seeds_for(0.3, 0.1)
    t = stats.t.ppf(0.95, np.array([n - 2, n - 1]))
    assert t[1] * 0.3 / np.sqrt(n) <= 0.1 < t[0] * 0.3 / np.sqrt(n - 1)
    assert designs.seeds_for(0.3, 0.1) > designs.seeds_for(0.15, 0.1)


def test_bounds_hold_where_many_seeds_are_censored():
    """Switch points N(2.4, 0.3) d on the paper's grid up to 2.5 d: about a third of the
    seeds stand at every spacing; what is reported (an interval, or a bound on the side
    the data support) still holds the truth about nine times in ten."""
    paper = designs.Design("paper", (0.5, 1.0, 1.5, 2.0, 2.5), 0.15, 3)
    r = designs.coverage(2.4, 0.3, 10, paper, 400, level=0.9, rng_seed=7)
    assert r["n_bound"] > 100
    assert r["coverage"] >= 0.86, r


STAIRCASE = designs.Design("staircase, 0.125 d steps", (0.0,), 0.125, 8, around_pilot=True,
                           expand=True)


@pytest.mark.parametrize("n_seeds", [5, 20])
@pytest.mark.parametrize("mean, sd", [(1.64, 0.11), (1.72, 0.29)])
def test_the_staircase_in_two_stages_covers_87_to_93_percent(mean, sd, n_seeds):
    """2000 two-stage studies, as refine.design staircase runs them: 3 pilot seeds on the
    default design, the others stepping by 0.125 d from the pilot's MLE; switch points at
    the default study's narrow (mu 0.3) and wide (mu 0.55) spread."""
    r = designs.coverage(mean, sd, n_seeds, STAIRCASE, 2000, level=0.9, rng_seed=n_seeds,
                         pilot_design=DEFAULT)
    assert r["n_none"] <= 20
    assert 0.87 <= r["coverage"] <= 0.93, r


def test_two_stages_place_the_others_at_the_pilots_estimate():
    """A pilot of 3 seeds bisected on the default grid; the others start at its MLE: with
    every switch at 1.6 d they bracket 1.6 d within one 0.125 d step from there."""
    xs = np.full(6, 1.6)
    st = designs.two_stage(xs, STAIRCASE, DEFAULT, 3)
    assert len(st["lo"]) == 6
    assert np.all(st["lo"] < 1.6) and np.all(st["hi"] > 1.6)
    assert np.all(st["hi"][3:] - st["lo"][3:] <= 0.125 + 1e-9)
    assert designs.two_stage(xs[:3], STAIRCASE, DEFAULT, 3)["n_runs"] == designs.study(
        xs[:3], DEFAULT)["n_runs"]


# the spacings benchmarks/lift_protocols.py runs every protocol at: 1-2 d, 0.25 d apart
PROTOCOL_GRID = designs.Design("grid", (1.0, 1.25, 1.5, 1.75, 2.0), 0.25, 0)


@pytest.mark.parametrize("design", [PROTOCOL_GRID, DEFAULT], ids=["grid", "default"])
@pytest.mark.parametrize("sd_shift", [0.0, 0.2])
def test_the_paired_difference_covers_the_true_shift(design, sd_shift):
    """2000 paired comparisons: a protocol that moves each pour's switch by 0.15 d, plus
    the pour's own response N(0, sd_shift); the 90 % interval of the paired difference
    (or its bound) holds 0.15 d 87-95 % of the time. Where the two protocols mostly
    agree within one bracket (sd_shift 0) it holds it more often: the interval cannot be
    narrower than the brackets."""
    r = designs.paired_coverage(1.55, 0.15, 0.15, sd_shift, 5, design, 2000, 0.9,
                                rng_seed=11)
    assert r["n_none"] <= 20
    # a bound counts as covering when the truth is on its side: few studies may end so
    assert r["n_bound"] <= 300, r
    assert r["coverage"] >= 0.87, r
    if sd_shift:  # pours that respond apart: calibrated, not merely wide
        assert r["coverage"] <= 0.95, r


def test_the_paired_interval_is_no_narrower_than_the_brackets():
    """No shift, every pour responding alike: on the 0.25 d grid 20 seeds leave the
    paired half-width near the grid step, while bisection to 0.1 d reaches about half of
    0.1 d: to read a protocol's shift to +-0.1 d, the brackets must be that fine."""
    coarse, fine = (designs.paired_coverage(1.55, 0.15, 0.0, 0.0, 20, d, 300, 0.9,
                                            rng_seed=3)["half_width"]
                    for d in (PROTOCOL_GRID, DEFAULT))
    assert coarse > 0.2
    assert fine < 0.1

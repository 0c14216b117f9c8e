import numpy as np
import pytest

from elastogranular import fit

H_D = 13.9  # H_i / d


def synthetic(S_c, gamma=0.9, slope=0.05, noise=0.01, seeds=3, rng=None):
    """Heights with an injected S_c: collapsed branch crosses gamma at N_c = H_D / S_c."""
    rng = rng or np.random.default_rng(0)
    S_i = np.array([0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5])
    N_S = np.tile(H_D / S_i, seeds)
    seed = np.repeat(np.arange(seeds), len(S_i))
    N_c = H_D / S_c
    line = gamma + slope * (N_S - N_c)
    ratio = np.where(N_S > N_c + 1.0, 0.95, line) + rng.normal(0, noise, N_S.size)
    return N_S, ratio, seed


def test_recovers_injected_critical_spacing():
    N_S, ratio, _ = synthetic(1.1)
    r = fit.critical_spacing(N_S, ratio, H_D)
    assert r["reason"] == ""
    assert r["n_points"] >= 6
    assert abs(r["S_c_over_d"] - 1.1) < 3 * r["S_c_over_d_sigma"]
    assert r["S_c_over_d"] == pytest.approx(1.1, rel=0.05)
    assert r["slope"] == pytest.approx(0.05, rel=0.2)


def test_error_bar_is_calibrated():
    rng = np.random.default_rng(42)
    inside = 0
    trials = 200
    for _ in range(trials):
        N_S, ratio, _ = synthetic(1.0, noise=0.02, rng=rng)
        r = fit.critical_spacing(N_S, ratio, H_D)
        inside += abs(r["S_c_over_d"] - 1.0) < r["S_c_over_d_sigma"]
    assert 0.55 < inside / trials < 0.85  # ~68 % inside 1 sigma


def test_settled_standing_column_below_gamma_is_not_fitted():
    """A standing column that settled to just under gamma at small S_i must not bend the
    line: the fit keeps to the collapsed branch (spacings above the last standing one)."""
    N_S, ratio, seed = synthetic(1.0, noise=0.0)
    S_i = H_D / N_S
    ratio = np.where(S_i < 0.6, 0.95, ratio)
    ratio[np.flatnonzero(S_i < 0.6)[0]] = 0.899  # one seed at S_i = 0.5 d settled a little
    naive = fit.critical_spacing(N_S, ratio, H_D)
    branch = fit.critical_spacing(N_S, ratio, H_D, group=np.round(S_i, 6))
    assert branch["S_c_over_d"] == pytest.approx(1.0, rel=1e-6)
    assert abs(naive["S_c_over_d"] - 1.0) > 0.05  # the literal rule is pulled off


def test_exact_line_without_noise():
    N_S, ratio, _ = synthetic(0.8, noise=0.0)
    r = fit.critical_spacing(N_S, ratio, H_D)
    assert r["S_c_over_d"] == pytest.approx(0.8, rel=1e-9)


def test_bootstrap_brackets_truth():
    N_S, ratio, seed = synthetic(1.2, noise=0.01, seeds=4)
    lo, hi = fit.bootstrap(N_S, ratio, seed, H_D, n_boot=200, group=np.round(H_D / N_S, 6))
    assert lo < hi
    assert lo - 0.05 < 1.2 < hi + 0.05


@pytest.mark.parametrize(
    "N_S, ratio, reason",
    [
        ([10, 12, 14], [0.95, 0.96, 0.97], "only 0 collapsed"),
        ([10, 12], [0.5, 0.6], "only 2 collapsed"),
        ([10, 10, 10], [0.5, 0.6, 0.55], "one N_S"),
        ([5, 10, 15], [0.8, 0.6, 0.4], "not positive"),
        ([5, np.nan, 15], [0.5, 0.6, np.nan], "only 1 collapsed"),
    ],
)
def test_degenerate_inputs_give_nan_with_reason(N_S, ratio, reason):
    r = fit.critical_spacing(N_S, ratio, H_D)
    assert np.isnan(r["S_c_over_d"])
    assert reason in r["reason"]


def test_flat_collapsed_branch_is_not_extrapolated():
    """All columns slumped to the same heap: slope ~ 0 must not give a tiny S_c."""
    rng = np.random.default_rng(3)
    N_S = np.tile(H_D / np.array([0.75, 1.0, 1.5, 2.0, 2.5]), 2)
    ratio = 0.27 + 0.002 * N_S + rng.normal(0, 0.03, N_S.size)
    r = fit.critical_spacing(N_S, ratio, H_D)
    assert np.isnan(r["S_c_over_d"])
    assert "not significantly positive" in r["reason"]


def test_bootstrap_needs_two_seeds():
    N_S, ratio, seed = synthetic(1.0, seeds=1)
    assert all(np.isnan(fit.bootstrap(N_S, ratio, seed, H_D)))


def test_bootstrap_resamples_only_the_seeds_that_ran():
    """A merged study's line may lack seeds another line has (more_seeds): those seeds'
    NaN columns must not be drawn, or the interval would widen with seeds never run."""
    N_S, ratio, seed = synthetic(1.2, noise=0.02, seeds=3)
    group = np.round(H_D / N_S, 6)
    ran = fit.bootstrap(N_S, ratio, seed, H_D, n_boot=200, group=group)
    k = len(np.unique(N_S))
    padded = (np.concatenate([N_S, N_S[:k], N_S[:k]]),
              np.concatenate([ratio, np.full(2 * k, np.nan)]),
              np.concatenate([seed, np.full(k, 7), np.full(k, 8)]))
    assert np.isfinite(ran).all()
    assert fit.bootstrap(*padded, H_D, n_boot=200, group=np.concatenate([group, group[:2 * k]])
                         ) == pytest.approx(ran, rel=1e-12)

"""Critical spacing from final heights: the paper's Appendix A. Pure functions.

On the collapsed branch (S_i > S_c) H_f is linear in the number of spacings
N_S = H_i/S_i (each spacing keeps about S_c of column, the paper's Fig. 5). The branch is
the spacings above the largest one whose columns stand (seed median H_f >= gamma H_i);
on it, the points with H_f < gamma H_i are fitted, H_f/H_i = a + b N_S, by least squares,
and extrapolated to H_f/H_i = gamma: N_c = (gamma - a)/b, S_c/d = (H_i/d)/N_c. (Without
spacing groups, every point below gamma is fitted.) Restricting the fit to the branch
keeps a standing column that settled to just under gamma at small S_i out of the line.
The 1-sigma error comes from the fit covariance (propagated to S_c); a bootstrap over
seeds gives an interval. Too few collapsed points, or a slope not significantly positive
(< 2 sigma), gives NaN with a reason, never a made-up number.
"""

from __future__ import annotations

import numpy as np

MIN_POINTS = 3


def _linfit(x, y):
    A = np.column_stack([np.ones_like(x), x])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    n = len(x)
    resid = y - A @ coef
    dof = max(n - 2, 1)
    s2 = float(resid @ resid) / dof
    cov = s2 * np.linalg.inv(A.T @ A)
    return coef, cov


def collapsed_branch(N_S, ratio, group, gamma=0.9) -> np.ndarray:
    """Points on the collapsed side: groups (spacings) with fewer spacings N_S than every
    standing group (seed-median ratio >= gamma)."""
    N_S, ratio, group = map(np.asarray, (N_S, ratio, group))
    ok = np.isfinite(N_S) & np.isfinite(ratio)
    n_cut = np.inf
    for g in np.unique(group[ok]):
        m = ok & (group == g)
        if np.median(ratio[m]) >= gamma:
            n_cut = min(n_cut, float(np.mean(N_S[m])))
    means = {g: float(np.mean(N_S[ok & (group == g)])) for g in np.unique(group[ok])}
    return ok & np.array([g in means and means[g] < n_cut for g in group])


def critical_spacing(N_S, ratio, H_i_over_d, gamma=0.9, min_points=MIN_POINTS,
                     group=None) -> dict:
    """Fit collapsed points (ratio < gamma) of H_f/H_i vs N_S; extrapolate to gamma.

    N_S and ratio are 1-D arrays (NaNs dropped); H_i_over_d is the mean H_i/d; group
    (optional) labels each point's spacing S_i, restricting the fit to the collapsed branch.
    Returns S_c_over_d, its sigma, slope (of H_f/H_i per spacing, and of H_f/d per
    spacing, the latter ~ S_c/d by the paper's argument), n_points and reason.
    """
    N_S = np.asarray(N_S, float)
    ratio = np.asarray(ratio, float)
    ok = np.isfinite(N_S) & np.isfinite(ratio)
    sel = ok & (ratio < gamma)
    if group is not None:
        sel &= collapsed_branch(N_S, ratio, group, gamma)
    out = {"S_c_over_d": np.nan, "S_c_over_d_sigma": np.nan, "intercept": np.nan,
           "slope": np.nan, "slope_H_over_d": np.nan, "n_points": int(sel.sum()), "reason": ""}
    if sel.sum() < min_points:
        out["reason"] = f"only {int(sel.sum())} collapsed points (need {min_points})"
        return out
    x, y = N_S[sel], ratio[sel]
    if np.ptp(x) == 0:
        out["reason"] = "collapsed points all at one N_S"
        return out
    (a, b), cov = _linfit(x, y)
    out.update(intercept=a, slope=b, slope_H_over_d=b * H_i_over_d)
    if not b > 0:
        out["reason"] = f"fitted slope {b:.3g} is not positive: no crossing of gamma"
        return out
    sb = float(np.sqrt(cov[1, 1]))
    if b < 2 * sb:
        # A slope consistent with zero (e.g. every column collapsed into the same heap)
        # cannot be extrapolated: S_c lies below the sampled spacings' resolving power.
        out["reason"] = (f"fitted slope {b:.3g} +- {sb:.2g} is not significantly positive "
                         "(< 2 sigma): extrapolation to gamma undefined")
        return out
    Nc = (gamma - a) / b
    if not Nc > 0:
        out["reason"] = "extrapolated N_S at gamma is not positive"
        return out
    # dNc/da = -1/b, dNc/db = -(gamma - a)/b^2; S = H/N -> dS = -S/N dN
    J = np.array([-1 / b, -(gamma - a) / b**2])
    sN = float(np.sqrt(J @ cov @ J))
    S = H_i_over_d / Nc
    out.update(S_c_over_d=S, S_c_over_d_sigma=S / Nc * sN)
    return out


def bootstrap(N_S, ratio, seed_index, H_i_over_d, gamma=0.9, n_boot=400, rng_seed=0,
              level=0.68, group=None, min_points=MIN_POINTS) -> tuple[float, float]:
    """Interval of S_c/d from resampling seeds with replacement (whole columns of S_i)."""
    N_S, ratio, seed_index = map(np.asarray, (N_S, ratio, seed_index))
    group = None if group is None else np.asarray(group)
    # only seeds with finished runs: a merged study's line lacks the seeds other lines have
    seeds = np.unique(seed_index[np.isfinite(ratio)])
    if len(seeds) < 2:
        return np.nan, np.nan
    rng = np.random.default_rng(rng_seed)
    vals = []
    for _ in range(n_boot):
        pick = rng.choice(seeds, size=len(seeds), replace=True)
        idx = np.concatenate([np.flatnonzero(seed_index == s) for s in pick])
        r = critical_spacing(N_S[idx], ratio[idx], H_i_over_d, gamma, min_points,
                             None if group is None else group[idx])
        if np.isfinite(r["S_c_over_d"]):
            vals.append(r["S_c_over_d"])
    if len(vals) < n_boot / 2:
        return np.nan, np.nan
    q = (1 - level) / 2
    return float(np.quantile(vals, q)), float(np.quantile(vals, 1 - q))

"""S_c from interval-censored switch points: maximum likelihood with a calibrated interval.

Each seed (packing) of a line switches from standing to collapsed at its own spacing x,
which the study never sees exactly: it sees a bracket lo < x <= hi (refine.bracket), or
only a side of it when the seed stands at every sampled spacing (x > lo) or collapses at
the smallest (x <= hi). Those censored seeds are part of the sample, not dropped.

Model: the switch points of a line's packings are normal, x ~ N(m, s); S_c is m, the
spacing at which half the packings stand. The log-likelihood of a seed is
log(Phi((hi - m)/s) - Phi((lo - m)/s)), with lo = -inf or hi = +inf where censored, as in
sensitivity (up-and-down, bisection) testing. (m, s) are fitted by maximum likelihood.

Interval: the profile likelihood ratio LR(m) = 2 (l_max - max_s l(m, s)), calibrated by
Student's t rather than chi-square: the interval is {m : LR(m) <= n log(1 + t^2/(n - 1))},
t the (1 + level)/2 quantile of t with n - 1 degrees of freedom. For exactly observed
normal data this is the t-interval itself (LR = n log(1 + t_m^2/(n - 1))); for brackets
and censored seeds it is the likelihood's own generalisation of it. A chi-square
threshold, like a percentile bootstrap over a handful of seeds, under-covers at 3-10
seeds. Coverage is checked by simulation (tests/test_switch_mle.py, designs.py).

Bounds: an interval end that is open (LR never reaches the threshold within the search
range) or lies outside the sampled spacings is not supported by the data, so the line
is reported as a bound, its other end (the one-sided (1 + level)/2 bound), never as a
value past the data. Where the likelihood bounds neither side (most seeds censored), the
sign test gives a distribution-free bound on the median instead, its confidence named.
Pure: arrays in, dict out.
"""

from __future__ import annotations

import numpy as np
from scipy import optimize, special, stats

# log s grid for the profile: from far below any bracket width to far above any spread
_LOG_S = np.linspace(np.log(2e-3), np.log(20.0), 64)


def _log_mass(lo, hi, m, s):
    """log P(lo < x <= hi) for x ~ N(m, s), broadcast; stable in both tails."""
    a, b = (lo - m) / s, (hi - m) / s
    flip = a > 0  # both ends in the upper tail: use the mirrored, lower-tail form
    a2, b2 = np.where(flip, -b, a), np.where(flip, -a, b)
    la, lb = special.log_ndtr(a2), special.log_ndtr(b2)
    with np.errstate(divide="ignore", invalid="ignore"):
        return lb + np.log1p(-np.exp(np.minimum(la - lb, 0.0)))


def _profile(lo, hi, m) -> tuple[np.ndarray, np.ndarray]:
    """max over s of the log-likelihood at each m (1-D), and the argmax s."""
    m = np.atleast_1d(np.asarray(m, float))
    s = np.exp(_LOG_S)
    ll = _log_mass(lo[None, None, :], hi[None, None, :], m[:, None, None],
                   s[None, :, None]).sum(axis=2)
    ll = np.where(np.isfinite(ll), ll, -np.inf)
    k = np.argmax(ll, axis=1)
    best = ll[np.arange(len(m)), k]
    # a parabola through the grid maximum and its neighbours (in log s) refines it
    inner = (k > 0) & (k < len(s) - 1)
    kk = np.clip(k, 1, len(s) - 2)
    y0, y1, y2 = (ll[np.arange(len(m)), kk + j] for j in (-1, 0, 1))
    den = y0 - 2 * y1 + y2
    with np.errstate(divide="ignore", invalid="ignore"):
        off = np.where(inner & (den < 0), 0.5 * (y0 - y2) / den, 0.0)
        peak = np.where(inner & (den < 0), y1 - 0.25 * (y0 - y2) * off, best)
    off = np.where(np.isfinite(peak), off, 0.0)
    peak = np.where(np.isfinite(peak), np.maximum(peak, best), best)
    s_best = np.exp(_LOG_S[kk] + off * (_LOG_S[1] - _LOG_S[0]))
    return peak, np.where(inner, s_best, s[k])


def threshold(n: int, level: float) -> float:
    """The t-calibrated profile-likelihood-ratio threshold for n seeds at ``level``."""
    t = stats.t.ppf((1 + level) / 2, n - 1)
    return float(n * np.log1p(t * t / (n - 1)))


def _mle_interval(lo, hi, s_min: float, s_max: float, c: float):
    """(the MLE of the mean switch point, the fitted spread, the interval's ends: NaN where
    the likelihood ratio does not reach ``c`` within a span past the sampled spacings)."""
    span = max(s_max - s_min, 0.5)
    grid = np.linspace(s_min - span, s_max + span, 49)
    prof, _ = _profile(lo, hi, grid)
    k = int(np.argmax(prof))
    a, b = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    res = optimize.minimize_scalar(lambda m: -_profile(lo, hi, m)[0][0], bounds=(a, b),
                                   method="bounded", options={"xatol": 1e-5})
    m_hat = float(res.x) if -res.fun >= prof[k] else float(grid[k])
    l_max, s_hat = (float(x[0]) for x in _profile(lo, hi, m_hat))

    def excess(m):
        return 2 * (l_max - _profile(lo, hi, m)[0][0]) - c

    L, U = (float(optimize.brentq(excess, edge, m_hat, xtol=1e-5)) if excess(edge) > 0
            else np.nan for edge in (grid[0], grid[-1]))
    return m_hat, s_hat, L, U


def fit(lo, hi, level: float = 0.9, S_range: tuple[float, float] | None = None) -> dict:
    """Maximum-likelihood S_c of one line from its seeds' brackets (see the module docstring).

    ``lo``/``hi``: one per seed, the bracket [d] (NaN or -inf for lo where the seed
    collapses at the smallest spacing; NaN or +inf for hi where it stands at every one).
    ``S_range``: the line's smallest and largest sampled spacings (default: the finite
    bracket ends). Returns S_c (NaN when only bounded), lo/hi (the interval), bound ('<',
    '>' or '') and bound_value, sigma (the fitted spread of the switch points), n_seeds,
    n_censored and reason (why S_c is NaN or has no interval)."""
    lo = np.asarray(lo, float).copy()
    hi = np.asarray(hi, float).copy()
    lo[~np.isfinite(lo)] = -np.inf
    hi[~np.isfinite(hi)] = np.inf
    n = len(lo)
    out = {"S_c": np.nan, "lo": np.nan, "hi": np.nan, "bound": "", "bound_value": np.nan,
           "sigma": np.nan, "n_seeds": n,
           "n_censored": int(np.sum(~np.isfinite(lo) | ~np.isfinite(hi))), "reason": ""}
    ends = np.concatenate([lo[np.isfinite(lo)], hi[np.isfinite(hi)]])
    if n == 0 or not len(ends):
        return {**out, "reason": "no seed" if n == 0 else "no seed has a finite bracket end"}
    s_min, s_max = S_range if S_range is not None else (ends.min(), ends.max())
    if n == 1:
        if np.isfinite(lo[0]) and np.isfinite(hi[0]):
            return {**out, "S_c": float((lo[0] + hi[0]) / 2),
                    "reason": "one seed: its bracket's midpoint, no interval"}
        side = "<" if np.isfinite(hi[0]) else ">"
        return {**out, "bound": side, "bound_value": float(hi[0] if side == "<" else lo[0]),
                "reason": "one seed, censored: a bound"}
    m_hat, s_hat, L, U = _mle_interval(lo, hi, s_min, s_max, threshold(n, level))
    out["sigma"] = s_hat
    inside_lo = np.isfinite(L) and L >= s_min - 1e-9
    inside_hi = np.isfinite(U) and U <= s_max + 1e-9
    if inside_lo and inside_hi and s_min <= m_hat <= s_max:
        return {**out, "S_c": m_hat, "lo": L, "hi": U}
    if inside_lo and L <= s_max:
        return {**out, "bound": ">", "bound_value": L,
                "reason": "the interval's upper end lies past the largest sampled spacing: "
                          "a lower bound"}
    if inside_hi and U >= s_min:
        return {**out, "bound": "<", "bound_value": U,
                "reason": "the interval's lower end lies below the smallest sampled spacing: "
                          "an upper bound"}
    return {**out, **_sign_bound(lo, hi, level)}


def _sign_bound(lo, hi, level: float) -> dict:
    """Where the likelihood bounds neither side, a distribution-free bound on the median
    switch point from the side more seeds are censored on: x_i > lo_i, so the median lies
    above lo_(r) (the r-th smallest lower end) with the sign test's confidence
    P(Bin(n, 1/2) >= r); r is the largest rank reaching (1 + level)/2, else 1. The upper
    bound mirrors it."""
    n = len(lo)
    upper = np.sum(~np.isfinite(lo)) > np.sum(~np.isfinite(hi))
    ends = np.sort(-hi if upper else lo)
    conf = stats.binom.sf(np.arange(n), n, 0.5)  # P(Bin >= r) for r = 1..n
    ok = np.nonzero(conf >= (1 + level) / 2)[0]
    r = int(ok.max()) + 1 if len(ok) else 1
    val = ends[r - 1]
    if not np.isfinite(val):
        return {"reason": "the data bound S_c on neither side within the sampled spacings"}
    side = "an upper" if upper else "a lower"
    return {"bound": "<" if upper else ">", "bound_value": float(-val if upper else val),
            "reason": f"the likelihood bounds neither side; {side} bound on the median from "
                      f"the sign test ({100 * conf[r - 1]:.4g} % one-sided, {r} of {n} seeds' "
                      "ends)"}

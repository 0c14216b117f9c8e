"""When a column stands: the two criteria S_c is read by, and a line's own gamma. Pure.

Height (the paper's): a column stands when H_f >= gamma H_i. The paper's gamma is per
material: "the fraction of H_i that most columns tended to surpass when S_i << S_c"
(Appendix A). ``line_gamma`` applies that rule to a line's own runs: the plateau is every
column at S_i <= plateau_fraction * S_ref (S_ref: the line's S_c by the escape criterion,
which does not read height), and gamma is the ``quantile`` of their H_f/H_i (0.1: nine
columns in ten reach it; the order statistic at that rank), with a distribution-free
order-statistic interval.

Escape (read beside it): a column stands when at least ``keep`` of its grains are still on
its footprint (n_remaining / n_grains). It does not read the top grain's height, so a
column that settled or lost a few cap grains stands by it.

Where they disagree on a column, ``disagreement`` says why: 'settled' (height lost, under
2 % of the grains: compaction), 'lost cap' (height lost with a few grains, fewer than
the escape criterion counts) or 'bulged' (grains left the footprint while the top held).
"""

from __future__ import annotations

import numpy as np
from scipy import stats

SETTLED_KEEP = 0.98  # a column that kept this much and still lost height only compacted


def order_interval(n: int, q: float, level: float) -> tuple[int | None, int | None]:
    """Ranks (1-based) r, s with P(x_(r) <= xi_q <= x_(s)) >= level for n draws of any
    continuous distribution; None where no rank reaches its (1 - level)/2 tail."""
    tail = (1 - level) / 2
    k = np.arange(n + 1)
    # P(x_(r) <= xi_q) = P(Bin(n, q) >= r); P(x_(s) >= xi_q) = P(Bin(n, q) <= s - 1)
    ge = stats.binom.sf(k - 1, n, q)
    le = stats.binom.cdf(k - 1, n, q)
    r = [int(i) for i in k[1:] if ge[i] >= 1 - tail]
    s = [int(i) for i in k[1:] if le[i] >= 1 - tail]
    return (max(r) if r else None), (min(s) if s else None)


def line_gamma(S, ratio, S_ref: float, plateau_fraction: float = 0.6, quantile: float = 0.1,
               level: float = 0.9) -> dict:
    """The paper's gamma for one line (see the module docstring). ``S`` [d], ``ratio``
    H_f/H_i per run (NaN: not run); ``S_ref`` [d], the line's S_c without gamma. Returns
    gamma, lo, hi (its interval; NaN where open), n_plateau, S_plateau_max [d] and reason
    (why gamma is NaN)."""
    S, ratio = np.asarray(S, float), np.asarray(ratio, float)
    out = {"gamma": np.nan, "lo": np.nan, "hi": np.nan, "n_plateau": 0,
           "S_plateau_max": np.nan, "reason": ""}
    if not np.isfinite(S_ref):
        return {**out, "reason": "no S_c without gamma to place the plateau"}
    sel = np.isfinite(ratio) & (S <= plateau_fraction * S_ref + 1e-9)
    if not sel.any():
        return {**out, "reason": f"no column at S_i <= {plateau_fraction:g} x "
                                 f"{S_ref:.3g} d"}
    x = np.sort(ratio[sel])
    r, s = order_interval(len(x), quantile, level)
    # an order statistic (a plateau value itself), so that ties at gamma count as standing
    return {**out, "gamma": float(np.quantile(x, quantile, method="inverted_cdf")),
            "n_plateau": len(x),
            "lo": float(x[r - 1]) if r else np.nan, "hi": float(x[s - 1]) if s else np.nan,
            "S_plateau_max": float(S[sel].max())}


def disagreement(ratio, kept, gamma: float, keep: float) -> np.ndarray:
    """Per column, why the height and escape criteria disagree ('' where they agree or
    the column did not run): 'settled', 'lost cap' or 'bulged'."""
    ratio, kept = np.asarray(ratio, float), np.asarray(kept, float)
    ok = np.isfinite(ratio) & np.isfinite(kept)
    h_stand, e_stand = ratio >= gamma, kept >= keep
    why = np.full(ratio.shape, "", dtype=object)
    low = ok & ~h_stand & e_stand
    why[low & (kept >= SETTLED_KEEP)] = "settled"
    why[low & (kept < SETTLED_KEEP)] = "lost cap"
    why[ok & h_stand & ~e_stand] = "bulged"
    return why

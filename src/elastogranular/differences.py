"""The difference of two S_c estimates from seeds' brackets: paired seed by seed where
both lift the same pours, else two seed ensembles, with a bootstrap interval or a bound.
Pure; the accuracy study and the paper study's benchmarks compare lines with it."""

from __future__ import annotations

import numpy as np


def crossing_limits(lo, hi, kind) -> tuple[np.ndarray, np.ndarray]:
    """Per seed, the interval holding its crossing [d]: its bracket; (0, hi) when it
    collapses at every sampled spacing; (lo, inf) when it stands at every one; NaN when
    the seed has no finished run."""
    lo, hi, kind = np.asarray(lo, float), np.asarray(hi, float), np.asarray(kind)
    a = np.where(kind == "all_fall", 0.0, lo)
    b = np.where(kind == "all_stand", np.inf, hi)
    none = ~np.isin(kind, ("bracket", "all_fall", "all_stand"))
    return np.where(none, np.nan, a), np.where(none, np.nan, b)


def difference(x: tuple, r: tuple, paired: bool, n_boot: int = 400, level: float = 0.9,
               rng_seed: int = 0) -> dict:
    """S_c(X) - S_c(R) [d] from per-seed crossing limits ((lo, hi, kind) of each, as in
    crossing_limits).

    Paired (X lifted R's pours): the mean over their common seeds of each seed's
    difference; its interval is a bootstrap over those seeds with both crossings redrawn
    inside their brackets. Unpaired: the difference of the two seed means, each
    bootstrapped on its own. A censored crossing makes the difference a bound: '<' when X
    collapses at its smallest spacing or R stands at its largest (the bootstrap's upper
    quantile of the seeds' largest possible differences), '>' the other way round; both
    ways at once give no bound."""
    xa, xb = crossing_limits(*x)
    ra, rb = crossing_limits(*r)
    xk, rk = np.asarray(x[2]), np.asarray(r[2])
    out = {"value": np.nan, "lo": np.nan, "hi": np.nan, "bound": "", "bound_value": np.nan,
           "n": 0, "reason": ""}
    if paired:
        ok = np.isfinite(xa) & np.isfinite(ra)
        okx = okr = ok
    else:
        okx, okr = np.isfinite(xa), np.isfinite(ra)
    if not okx.any() or not okr.any():
        return {**out, "reason": "no seed with finished runs of both"}
    xa, xb, xk, ra, rb, rk = xa[okx], xb[okx], xk[okx], ra[okr], rb[okr], rk[okr]
    out["n"] = int(okx.sum()) if paired else int(min(okx.sum(), okr.sum()))
    upper = (xk == "all_fall").any() or (rk == "all_stand").any()  # only bounded above
    lower = (xk == "all_stand").any() or (rk == "all_fall").any()  # only bounded below
    if upper and lower:
        return {**out, "reason": "crossings censored both ways: no bound"}
    rng = np.random.default_rng(rng_seed)
    q = ((1 - level) / 2, (1 + level) / 2)
    boot = np.empty(n_boot)
    for i in range(n_boot):
        kx = rng.integers(0, len(xa), len(xa))
        kr = kx if paired else rng.integers(0, len(ra), len(ra))
        if upper:  # the largest each seed's difference can be
            boot[i] = xb[kx].mean() - ra[kr].mean()
        elif lower:
            boot[i] = xa[kx].mean() - rb[kr].mean()
        else:
            boot[i] = rng.uniform(xa[kx], xb[kx]).mean() - rng.uniform(ra[kr], rb[kr]).mean()
    if upper or lower:
        val = float(np.quantile(boot, q[1] if upper else q[0]))
        return {**out, "bound": "<" if upper else ">", "bound_value": val,
                "reason": "a crossing lies outside its chain's sampled spacings: a bound"}
    out["value"] = float(((xa + xb) / 2).mean() - ((ra + rb) / 2).mean())
    if out["n"] < 2:
        return {**out, "reason": "one seed: no interval"}
    out["lo"], out["hi"] = (float(v) for v in np.quantile(boot, q))
    return out

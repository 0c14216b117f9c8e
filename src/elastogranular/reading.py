"""How a line's runs are read into S_c: both criteria, the line's gamma, the censored MLE,
and the measured angle of repose the theory is compared at.

Per (mu, B) line: each seed's bracket by the escape criterion (kept fraction >= keep),
then the line's gamma by the paper's rule from its plateau (criteria.line_gamma, placed by
the escape S_c), then each seed's bracket by height at that gamma, and at the fixed gamma
for comparison; each set of brackets gives S_c by switch_mle.fit (an interval that
covers, or a bound). ``variables`` lays a grid of lines out as critical_spacing.nc
variables. Pure.
"""

from __future__ import annotations

import numpy as np
from scipy import stats

from . import criteria, refine, switch_mle, theory

# the three readings of a line, as variable-name prefixes of critical_spacing.nc
READINGS = {
    "S_c_mle": "S_c / d by height at the line's gamma (censored normal MLE of the seeds' "
               "switch points)",
    "S_c_escape": "S_c / d by escape: a column stands while it keeps `keep` of its grains on "
                  "the footprint (censored normal MLE)",
    "S_c_mle_fixed_gamma": "S_c / d by height at the fixed gamma (censored normal MLE)",
}
WHY = ("settled", "lost cap", "bulged")


def brackets(S, value, seed, threshold: float) -> tuple[np.ndarray, np.ndarray, list, list]:
    """Each seed's switch (refine.bracket) of ``value >= threshold``: lo, hi (NaN where
    censored), kind and the seed, for the seeds with a finished run."""
    S, value, seed = (np.asarray(x) for x in (S, value, seed))
    seeds = [s for s in np.unique(seed) if np.isfinite(value[seed == s]).any()]
    br = [refine.bracket(S[seed == s], value[seed == s], threshold) for s in seeds]
    return (np.array([b["lo"] for b in br]), np.array([b["hi"] for b in br]),
            [b["kind"] for b in br], seeds)


def estimate(S, value, seed, threshold: float, level: float) -> dict:
    """S_c of a line whose columns stand where ``value >= threshold`` (switch_mle.fit on
    each seed's bracket, inside the line's sampled spacings)."""
    S, value = np.asarray(S, float), np.asarray(value, float)
    ok = np.isfinite(value)
    if not ok.any():
        return {**switch_mle.fit([], [], level), "n_bracketed": 0, "seed_brackets": {}}
    lo, hi, kinds, seeds = brackets(S, value, seed, threshold)
    r = switch_mle.fit(lo, hi, level, (float(S[ok].min()), float(S[ok].max())))
    return {**r, "n_bracketed": kinds.count("bracket"),
            "seed_brackets": dict(zip(seeds, zip(lo, hi, strict=True), strict=True))}


def paired_difference(a: dict, b: dict, level: float = 0.9) -> dict:
    """S_c(a) - S_c(b) from two readings on the same pours (``estimate`` results): each
    shared seed's switch difference lies in [lo_a - hi_b, hi_a - lo_b] (open where either
    is censored); switch_mle.fit on those brackets gives the mean difference with its
    interval, or a bound. Paired, so the packings' own spread cancels."""
    shared = sorted(set(a["seed_brackets"]) & set(b["seed_brackets"]))
    lo = np.array([a["seed_brackets"][s][0] - b["seed_brackets"][s][1] for s in shared])
    hi = np.array([a["seed_brackets"][s][1] - b["seed_brackets"][s][0] for s in shared])
    with np.errstate(invalid="ignore"):
        lo, hi = np.where(np.isnan(lo), -np.inf, lo), np.where(np.isnan(hi), np.inf, hi)
    # a seed censored on opposite sides in the two readings says nothing of the difference
    keep = np.isfinite(lo) | np.isfinite(hi)
    return switch_mle.fit(lo[keep], hi[keep], level)


def _reference(e: dict) -> float:
    """The S_c that places a line's plateau: the estimate, or its lower bound."""
    if np.isfinite(e["S_c"]):
        return e["S_c"]
    return e["bound_value"] if e["bound"] == ">" else np.nan


def read_line(S, ratio, kept, seed, gamma: float = 0.9, rule: str = "plateau",
              keep: float = 0.9, plateau_fraction: float = 0.6, quantile: float = 0.1,
              level: float = 0.9) -> dict:
    """One line read both ways (see the module docstring). Flat arrays over runs: ``S``
    [d], ``ratio`` H_f/H_i, ``kept`` n_remaining/n_grains (NaN: not run), ``seed``.
    ``rule``: 'plateau' (the paper's gamma from the line's plateau; the fixed ``gamma``
    where it has none) or 'fixed'. Returns the readings (READINGS), gamma (its value,
    interval, plateau and source) and the columns on which the criteria disagree, by why."""
    esc = estimate(S, kept, seed, keep, level)
    if rule == "fixed":
        g = {"gamma": gamma, "lo": np.nan, "hi": np.nan, "n_plateau": 0,
             "S_plateau_max": np.nan, "reason": "fixed gamma (fit.gamma_rule: fixed)"}
    else:
        g = criteria.line_gamma(S, ratio, _reference(esc), plateau_fraction, quantile, level)
    source = "plateau" if np.isfinite(g["gamma"]) else "fixed"
    g_use = g["gamma"] if source == "plateau" else gamma
    why = criteria.disagreement(ratio, kept, g_use, keep)
    return {"S_c_mle": estimate(S, ratio, seed, g_use, level), "S_c_escape": esc,
            "S_c_mle_fixed_gamma": estimate(S, ratio, seed, gamma, level),
            "gamma": {**g, "value": g_use, "source": source if rule == "plateau" else "fixed"},
            "disagree": {w: int(np.sum(why == w)) for w in WHY}}


class _Grid:
    """Variables over (mu, B) from ``lines`` {(i, j): read_line(...)}."""

    dims = ("mu", "B")

    def __init__(self, lines: dict, shape: tuple[int, int]):
        self.lines, self.shape = lines, shape

    def grid(self, get, dtype=float, fill=np.nan) -> np.ndarray:
        a = np.full(self.shape, fill, dtype=dtype)
        for (i, j), r in self.lines.items():
            a[i, j] = get(r)
        return a

    def var(self, get, units: str, long: str, dtype=float, fill=np.nan) -> tuple:
        a = self.grid(get, dtype, fill)
        return (self.dims, a.astype(str) if a.dtype == object else a,
                {"units": units, "long_name": long})


def _seed_brackets(g: _Grid, p: str, seeds: list) -> dict:
    out = {}
    for end, k in (("lo", 0), ("hi", 1)):
        a = np.full(g.shape + (len(seeds),), np.nan)
        for (i, j), r in g.lines.items():
            for sd, br in r[p]["seed_brackets"].items():
                a[i, j, seeds.index(sd)] = br[k]
        out[f"{p}_seed_{end}_over_d"] = (g.dims + ("seed",), a, {
            "units": "1", "long_name": f"each seed's bracket of its switch, {end} end / d "
            f"({p}; NaN: censored there, or not run)"})
    return out


def _reading_vars(g: _Grid, p: str, what: str, level: float) -> dict:
    lev = f"{100 * level:g} %"
    return {
        f"{p}_over_d": g.var(lambda r: r[p]["S_c"], "1", what),
        f"{p}_lo_over_d": g.var(lambda r: r[p]["lo"], "1", f"lower end of the {lev} "
                                f"t-calibrated profile-likelihood interval of {p}"),
        f"{p}_hi_over_d": g.var(lambda r: r[p]["hi"], "1",
                                f"upper end of the {lev} interval of {p}"),
        f"{p}_bound": g.var(lambda r: r[p]["bound"], "",
                            f"'<' or '>': {p} is only bounded (its value is NaN)", object, ""),
        f"{p}_bound_over_d": g.var(lambda r: r[p]["bound_value"], "1",
                                   f"the bound on {p} / d (a one-sided "
                                   f"{100 * (1 + level) / 2:g} % bound)"),
        f"{p}_sigma_over_d": g.var(lambda r: r[p]["sigma"], "1",
                                   "fitted spread (sd) of the seeds' switch points / d"),
        f"{p}_n_censored": g.var(lambda r: r[p]["n_censored"], "1",
                                 "seeds that stand at every or collapse at the smallest "
                                 "sampled spacing (censored, kept in the likelihood)", int, 0),
        f"{p}_reason": g.var(lambda r: r[p]["reason"], "",
                             f"why {p} is NaN or has no interval", object, ""),
    }


def _gamma_vars(g: _Grid, level: float) -> dict:
    lev = f"{100 * level:g} %"
    return {
        "gamma_line": g.var(lambda r: r["gamma"]["value"], "1",
                            "gamma the line is read at: the quantile of H_f/H_i on its "
                            "plateau (S_i << S_c), the paper's rule; the fixed gamma where it "
                            "has none"),
        "gamma_line_lo": g.var(lambda r: r["gamma"]["lo"], "1",
                               f"lower end of the {lev} order-statistic interval of gamma_line"),
        "gamma_line_hi": g.var(lambda r: r["gamma"]["hi"], "1",
                               f"upper end of the {lev} order-statistic interval of gamma_line"),
        "gamma_line_source": g.var(lambda r: r["gamma"]["source"], "", "plateau | fixed",
                                   object, ""),
        "gamma_n_plateau": g.var(lambda r: r["gamma"]["n_plateau"], "1",
                                 "columns on the plateau gamma_line is read from", int, 0),
        "gamma_plateau_max_S_over_d": g.var(lambda r: r["gamma"]["S_plateau_max"], "1",
                                            "largest spacing on the plateau / d"),
    }


def variables(lines: dict, mus, Bs, level: float, keep: float, seeds=()) -> dict:
    """critical_spacing.nc variables from ``lines`` {(i, j): read_line(...)} over (mu, B);
    each reading's per-seed brackets over ``seeds`` too (for paired comparisons)."""
    g = _Grid(lines, (len(mus), len(Bs)))
    out = {}
    for p, what in READINGS.items():
        out |= _seed_brackets(g, p, list(seeds))
        out |= _reading_vars(g, p, what.replace("`keep`", f"{keep:g}"), level)
    out |= _gamma_vars(g, level)
    for w in WHY:
        out["n_disagree_" + w.replace(" ", "_")] = g.var(
            lambda r, w=w: r["disagree"][w], "1", "columns the height criterion scores "
            f"collapsed and the escape criterion standing, or the reverse: '{w}' "
            "(criteria.disagreement)", int, 0)
    return out


def measured_alpha(repose, mus, Bs, geo: dict, phi_rlp: float, level: float) -> dict:
    """The measured angle of repose per mu (seed mean of ``repose``, the pile study's
    repose.nc or None, with its t-interval over seeds) and the theory at it, as
    critical_spacing.nc variables; NaN where no pile of that mu has a flank."""
    n = len(mus)
    a, lo, hi, ns = (np.full(n, np.nan) for _ in range(4))
    for i, mu in enumerate(mus):
        if repose is None or not np.isclose(repose["mu"].values, mu).any():
            continue
        x = repose["repose_angle"].sel(mu=mu, method="nearest").values
        x = x[np.isfinite(x)]
        ns[i] = len(x)
        if len(x):
            a[i] = x.mean()
        if len(x) > 1:
            h = stats.t.ppf((1 + level) / 2, len(x) - 1) * x.std(ddof=1) / np.sqrt(len(x))
            lo[i], hi[i] = a[i] - h, a[i] + h
    def at(x):
        return theory.critical_spacing_at_alpha(
            np.radians(x)[:, None], np.asarray(Bs)[None, :], geo["rho_g"], geo["g"],
            geo["H_i"], geo["R_mold"], geo["h"], phi_rlp)
    th = at(a)
    lev = f"{100 * level:g} %"
    return {
        "alpha_measured": ("mu", a, {"units": "degree", "long_name": "measured angle of "
                                     "repose (seed mean of the piles, repose.nc)"}),
        "alpha_measured_lo": ("mu", lo, {"units": "degree", "long_name": f"lower end of the "
                                         f"{lev} t-interval of alpha_measured over seeds"}),
        "alpha_measured_hi": ("mu", hi, {"units": "degree", "long_name": f"upper end of the "
                                         f"{lev} t-interval of alpha_measured over seeds"}),
        "alpha_measured_n_piles": ("mu", ns, {"units": "1", "long_name": "piles behind "
                                              "alpha_measured"}),
        "theory_S_c_at_alpha_measured_over_d": (("mu", "B"), th, {
            "units": "1", "long_name": "theory S_c/d = max of branches at the measured angle "
                                       "of repose"}),
        # the theory rises with alpha: its values at the interval's ends bound it
        "theory_S_c_at_alpha_measured_lo_over_d": (("mu", "B"), at(lo), {
            "units": "1", "long_name": "the theory at alpha_measured_lo"}),
        "theory_S_c_at_alpha_measured_hi_over_d": (("mu", "B"), at(hi), {
            "units": "1", "long_name": "the theory at alpha_measured_hi"}),
    }

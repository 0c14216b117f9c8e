"""S_c per (mu, B) line from heights.nc: the transition estimate and the Appendix-A fit
with their seed bootstrap, the reading (each line's gamma, by height and by escape, the
censored MLE), the measured angle of repose and the theory. Pure: heights in, dataset
out (critical_spacing.nc)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import fit, provenance, theory
from .gather import GEOMETRY


def line_runs(line: xr.Dataset) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One (mu, B) line of a heights dataset as flat (S_i [d], H_f/H_i, seed) arrays over
    its (S_i, seed) runs (NaN ratio: not run), as refine.transition takes them."""
    ratio = line["H_f_over_H_i"].values.ravel()
    seed = np.broadcast_to(line["seed"].values, line["N_S"].shape).ravel()
    S = np.broadcast_to(line["S_i"].values[:, None], line["N_S"].shape).ravel()
    return S, ratio, seed


_RES = ("S_c_over_d", "S_c_over_d_sigma", "slope", "slope_H_over_d", "intercept")
_TR = ("tr", "tr_lo", "tr_hi", "tr_bound_value", "fit_bound_value", "boot_lo", "boot_hi",
       "env_lo", "env_hi")
_INTS = ("n_points", "in_bracket", "n_seeds", "n_bracketed", "n_non_monotone")
_TEXT = ("reason", "fit_bound", "tr_bound", "tr_reason")


def _empty(shape: tuple, n_seeds: int) -> dict:
    """The per-line arrays fit_all fills: floats, ints, texts, and each seed's bracket."""
    out = {k: np.full(shape, np.nan) for k in _RES + _TR}
    out.update({k: np.zeros(shape, int) for k in _INTS})
    out.update({k: np.full(shape, "", dtype=object) for k in _TEXT})
    out["seed_lo"] = np.full(shape + (n_seeds,), np.nan)
    out["seed_hi"] = np.full(shape + (n_seeds,), np.nan)
    out["seed_kind"] = np.full(shape + (n_seeds,), "", dtype=object)
    return out


def _transition_into(out: dict, ij: tuple, t: dict, seeds) -> None:
    """A line's transition estimate (refine.transition's ``t``) and its seeds' brackets."""
    out["tr"][ij], out["tr_lo"][ij], out["tr_hi"][ij] = t["S_c"], t["lo"], t["hi"]
    out["tr_bound_value"][ij] = t["bound_value"]
    out["tr_bound"][ij], out["tr_reason"][ij] = t["bound"], t["reason"]
    for k in ("n_seeds", "n_bracketed", "n_non_monotone"):
        out[k][ij] = t[k]
    for m, sd in enumerate(seeds):
        b = t["brackets"].get(sd, {"lo": np.nan, "hi": np.nan, "kind": "not run"})
        out["seed_lo"][ij + (m,)], out["seed_hi"][ij + (m,)] = b["lo"], b["hi"]
        out["seed_kind"][ij + (m,)] = b["kind"]
    br = out["seed_kind"][ij] == "bracket"
    if br.any():
        out["env_lo"][ij] = np.nanmin(out["seed_lo"][ij][br])
        out["env_hi"][ij] = np.nanmax(out["seed_hi"][ij][br])


def fated_of(line: xr.Dataset, ratio: np.ndarray) -> np.ndarray:
    """Which of a line's runs (as line_runs flattens them) stopped once their fate was
    decided (records from before fate_stop have none)."""
    if "fate_stopped" not in line:
        return np.zeros(ratio.shape, bool)
    return line["fate_stopped"].values.ravel() == 1


def _check_fated(fated, ratio, kept, gamma: float, keep: float, mu, B) -> None:
    """A column stopped at its fate is collapsed only if it had already fallen below the
    line's gamma and lost more than keep allows: a looser fate bound reads nothing."""
    bad = fated & ((ratio >= gamma) | (kept >= keep))
    if bad.any():
        raise ValueError(
            f"line mu = {mu:g}, B = {B:g}: {int(bad.sum())} column(s) stopped at their fate "
            f"(fate_stop) still stood by height at gamma = {gamma:.3g} or by escape at keep = "
            f"{keep:g} when they stopped, so their outcome is not decided: allowed fate_height "
            "< gamma and fate_kept < keep")


def _appendix_a_into(out: dict, ij: tuple, r: dict, lo_q: float, hi_q: float,
                     s_idx: np.ndarray, ok: np.ndarray) -> None:
    """A line's Appendix-A fit (fit.critical_spacing's ``r``, its bootstrap ends), kept
    inside the sampled spacings: outside them it is NaN with its bound."""
    S_min = float(s_idx[ok].min()) if ok.any() else np.nan
    S_max = float(s_idx[ok].max()) if ok.any() else np.nan
    S_fit = r["S_c_over_d"]
    if np.isfinite(S_fit) and not S_min <= S_fit <= S_max:
        below = S_fit < S_min
        r["reason"] = (f"the fit's S_c = {S_fit:.3g} d lies "
                       f"{'below the smallest' if below else 'above the largest'} "
                       f"sampled spacing ({S_min if below else S_max:g} d): "
                       "an extrapolation past the data, reported as a bound")
        out["fit_bound"][ij] = "<" if below else ">"
        out["fit_bound_value"][ij] = S_min if below else S_max
        r["S_c_over_d"] = r["S_c_over_d_sigma"] = np.nan
        lo_q = hi_q = np.nan
    for k in _RES:
        out[k][ij] = r[k]
    out["n_points"][ij], out["reason"][ij] = r["n_points"], r["reason"]
    out["boot_lo"][ij], out["boot_hi"][ij] = lo_q, hi_q
    out["in_bracket"][ij] = int(bool(out["env_lo"][ij] <= r["S_c_over_d"] <= out["env_hi"][ij]))


def _v(x, units, long):
    return (("mu", "B"), np.asarray(x), {"units": units, "long_name": long})


def _interval(name, lo, hi, what, lev, names=None):
    names = names or (f"{name}_lo_over_d", f"{name}_hi_over_d")
    return {n: _v(x, "1", f"{end} end of the {lev} seed-bootstrap interval of {what}")
            for n, x, end in zip(names, (lo, hi), ("lower", "upper"), strict=True)}


def _bound(name, kind, value, what):
    return {f"{name}_bound": _v(kind.astype(str), "", f"'<' or '>': {what} is only "
                                "bounded (its value is NaN)"),
            f"{name}_bound_over_d": _v(value, "1", f"the bound on {what} / d")}


def _transition_vars(o: dict, lev: str) -> dict:
    dims = ("mu", "B", "seed")
    return {
        "S_c_transition_over_d": _v(o["tr"], "1", "critical spacing / d: mean over seeds "
                                    "of each seed's standing-to-collapsed bracket midpoint"),
        **_interval("S_c_transition", o["tr_lo"], o["tr_hi"], "S_c_transition / d", lev),
        **_bound("S_c_transition", o["tr_bound"], o["tr_bound_value"], "the transition S_c"),
        "S_c_transition_reason": _v(o["tr_reason"].astype(str), "",
                                    "why S_c_transition is NaN or has no interval"),
        "n_seeds": _v(o["n_seeds"], "1", "seeds with finished runs"),
        "n_seeds_bracketed": _v(o["n_bracketed"], "1", "seeds whose switch from "
                                "standing to collapsed lies inside the sampled spacings"),
        "n_seeds_non_monotone": _v(o["n_non_monotone"], "1", "seeds that stand again "
                                   "above a spacing where they collapsed"),
        "seed_bracket_lo_over_d": (dims, o["seed_lo"], {
            "units": "1", "long_name": "largest standing spacing below the seed's first "
            "collapsed one / d"}),
        "seed_bracket_hi_over_d": (dims, o["seed_hi"], {
            "units": "1", "long_name": "smallest collapsed spacing of the seed / d"}),
        "seed_bracket_kind": (dims, o["seed_kind"].astype(str), {
            "long_name": "bracket | all_stand | all_fall | not run"}),
    }


def _appendix_a_vars(o: dict, d: float, lev: str) -> dict:
    return {
        "S_c_over_d": _v(o["S_c_over_d"], "1", "critical spacing / d (Appendix-A fit; NaN "
                         "outside the sampled spacings)"),
        "S_c": _v(o["S_c_over_d"] * d, "m", "critical spacing (Appendix-A fit)"),
        "S_c_over_d_sigma": _v(o["S_c_over_d_sigma"], "1", "1-sigma fit error of S_c/d"),
        "S_c_sigma": _v(o["S_c_over_d_sigma"] * d, "m", "1-sigma fit error of S_c"),
        **_interval("S_c", o["boot_lo"], o["boot_hi"], "the Appendix-A S_c/d", lev,
                    names=("S_c_over_d_boot_lo", "S_c_over_d_boot_hi")),
        **_bound("S_c", o["fit_bound"], o["fit_bound_value"],
                 "the Appendix-A S_c (outside the sampled spacings)"),
        "S_c_in_bracket": _v(o["in_bracket"], "1", "1 if the Appendix-A S_c lies where "
                             "the seeds switch from standing to collapsed"),
        "bracket_lo_over_d": _v(o["env_lo"], "1", "smallest seed bracket end: the seeds "
                                "switch between bracket_lo and bracket_hi"),
        "bracket_hi_over_d": _v(o["env_hi"], "1", "largest seed bracket end"),
        "slope": _v(o["slope"], "1", "fitted d(H_f/H_i)/dN_S on the collapsed branch"),
        "slope_H_over_d": _v(o["slope_H_over_d"], "1", "fitted d(H_f/d)/dN_S (paper: ~ S_c/d)"),
        "intercept": _v(o["intercept"], "1", "fitted H_f/H_i at N_S = 0"),
        "n_points": _v(o["n_points"], "1", "collapsed points used in the fit"),
        "fit_reason": _v(o["reason"].astype(str), "", "why S_c is NaN (empty if fitted)"),
    }


def _theory_vars(th: dict, shape: tuple) -> dict:
    return {
        "alpha": ("mu", np.degrees(th["alpha"][:, 0]), {"units": "degree",
                                                       "long_name": "arctan(mu)"}),
        "theory_S_c_f_over_d": _v(np.broadcast_to(th["S_c_f_over_d"], shape), "1",
                                  "theory friction branch 3 sin(alpha)"),
        "theory_S_c_B_over_d": _v(th["S_c_B_over_d"], "1",
                                  "theory bending branch (2 sin a + 1)/(1 + 2 beta_he)"),
        "theory_S_c_over_d": _v(th["S_c_over_d"], "1", "theory S_c/d = max of branches"),
        "beta_he": _v(np.broadcast_to(th["beta_he"], shape), "1", "hydroelastic scale"),
        "theory_branch": _v(th["branch"].astype(str), "", "controlling theory branch"),
    }


def _stamp(ds: xr.Dataset, heights: xr.Dataset, geo: dict, rc: dict, **settings) -> None:
    """The fit's settings, the theory's geometry and the provenance, as attributes."""
    for k, v_ in rc.items():
        ds.attrs[f"reading_{k}"] = v_
    for k, units in (("d", "m"), ("R_mold", "m"), ("H_i", "m"), ("h", "m"), ("rho_g", "kg m-3"),
                     ("g", "m s-2")):
        ds.attrs[f"theory_{k}"] = geo[k]
        ds.attrs[f"theory_{k}_units"] = units
    # the intervals are one bootstrap draw: its size (n_boot) and rng seed make them
    # reproducible
    ds.attrs.update(settings)
    for k in ("package_version", "lammps_version", "config_hash"):
        ds.attrs[k] = heights.attrs.get(k, "")
    ds.attrs.update({k: v for k, v in provenance.attrs().items() if k != "lammps_version"})


def fit_all(heights: xr.Dataset, gamma: float = 0.9, min_points: int = fit.MIN_POINTS,
            n_boot: int = 400, phi_rlp: float = theory.PHI_RLP, level: float = 0.9,
            rng_seed: int = 0, reading_cfg: dict | None = None,
            repose: xr.Dataset | None = None) -> xr.Dataset:
    """Per (mu, B): the transition estimate (refine.transition) and the Appendix-A fit with
    its seed bootstrap, both at confidence ``level``, and the theory with the runs' geometry.

    Appendix A is reported only inside the sampled spacings: a fitted S_c below the
    smallest (an extrapolation past the largest sampled N_S) or above the largest is NaN,
    with its reason and the bound it implies. Its flag ``S_c_in_bracket`` says whether it
    lies where the seeds switch from standing to collapsed.

    ``reading_cfg`` (rule, keep, plateau_fraction, quantile: reading.read_line) adds each
    line's gamma and its S_c by height at that gamma, by escape and at the fixed gamma
    (the censored MLE, reading.READINGS); ``repose`` (repose.nc of the same grains) adds
    the measured angle of repose and the theory at it."""
    from . import reading, refine

    rc = {"rule": "plateau", "keep": 0.9, "plateau_fraction": 0.6, "quantile": 0.1,
          **(reading_cfg or {})}
    geo = {k: heights.attrs[f"geometry_{k}"] for k in GEOMETRY if f"geometry_{k}" in heights.attrs}
    mus, Bs, seeds = heights["mu"].values, heights["B"].values, heights["seed"].values
    shape = (len(mus), len(Bs))
    out, lines = _empty(shape, len(seeds)), {}
    # N_S = H_i/(S_i d) with the nominal H_i (runner), so N_c maps back to a spacing with
    # that same H_i: S_c/d = (H_i/d)/N_c (the measured H_i is 1-4 % lower)
    H_d = geo["H_i"] / geo["d"]
    for i, mu in enumerate(mus):
        for j, B in enumerate(Bs):
            sub = heights.sel(mu=mu, B=B)
            s_idx, ratio, seed_idx = line_runs(sub)
            N_S = sub["N_S"].values.ravel()
            kept = ((sub["n_remaining"] / sub["n_grains"]).values.ravel()
                    if "n_remaining" in sub else np.full_like(ratio, np.nan))
            lines[i, j] = reading.read_line(s_idx, ratio, kept, seed_idx, gamma, level=level,
                                            **rc)
            fated = fated_of(sub, ratio)
            _check_fated(fated, ratio, kept, lines[i, j]["gamma"]["value"], rc["keep"], mu, B)
            t = refine.transition(s_idx, ratio, seed_idx, gamma, n_boot, level, rng_seed)
            _transition_into(out, (i, j), t, seeds)
            # a column stopped once its fate was decided has an upper bound for H_f, not its
            # rest height: its outcome counts, its height does not enter Appendix A's fit
            rest = np.where(fated, np.nan, ratio)
            r = fit.critical_spacing(N_S, rest, H_d, gamma, min_points, group=s_idx)
            lo_q, hi_q = fit.bootstrap(N_S, rest, seed_idx, H_d, gamma, n_boot, rng_seed,
                                       level=level, group=s_idx, min_points=min_points)
            _appendix_a_into(out, (i, j), r, lo_q, hi_q, s_idx, np.isfinite(ratio))
    th = theory.critical_spacing(mus[:, None], Bs[None, :], geo["rho_g"], geo["g"], geo["H_i"],
                                 geo["R_mold"], geo["h"], phi_rlp)
    lev = f"{100 * level:g} %"
    ds = xr.Dataset({**_transition_vars(out, lev), **_appendix_a_vars(out, geo["d"], lev),
                     **_theory_vars(th, shape)},
                    coords={"mu": heights["mu"], "B": heights["B"], "seed": heights["seed"]})
    ds = ds.assign(reading.variables(lines, mus, Bs, level, rc["keep"], seeds))
    ds = ds.assign(reading.measured_alpha(repose, mus, Bs, geo, phi_rlp, level))
    _stamp(ds, heights, geo, rc, theory_phi_rlp=phi_rlp, gamma=gamma, level=level,
           n_boot=n_boot, bootstrap_rng_seed=rng_seed)
    return ds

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
    lines = {}

    geo = {k: heights.attrs[f"geometry_{k}"] for k in GEOMETRY if f"geometry_{k}" in heights.attrs}
    mus, Bs, seeds = heights["mu"].values, heights["B"].values, heights["seed"].values
    shape = (len(mus), len(Bs))
    names = ["S_c_over_d", "S_c_over_d_sigma", "slope", "slope_H_over_d", "intercept"]
    tr_names = ["tr", "tr_lo", "tr_hi", "tr_bound_value", "fit_bound_value", "boot_lo",
                "boot_hi", "env_lo", "env_hi"]
    res = {k: np.full(shape, np.nan) for k in names + tr_names}
    ints = {k: np.zeros(shape, int) for k in ("n_points", "in_bracket", "n_seeds",
                                               "n_bracketed", "n_non_monotone")}
    text = {k: np.full(shape, "", dtype=object) for k in ("reason", "fit_bound", "tr_bound",
                                                          "tr_reason")}
    seed_lo = np.full(shape + (len(seeds),), np.nan)
    seed_hi = np.full(shape + (len(seeds),), np.nan)
    seed_kind = np.full(shape + (len(seeds),), "", dtype=object)
    for i, mu in enumerate(mus):
        for j, B in enumerate(Bs):
            sub = heights.sel(mu=mu, B=B)
            s_idx, ratio, seed_idx = line_runs(sub)
            N_S = sub["N_S"].values.ravel()
            ok = np.isfinite(ratio)
            kept = ((sub["n_remaining"] / sub["n_grains"]).values.ravel()
                    if "n_remaining" in sub else np.full_like(ratio, np.nan))
            lines[i, j] = reading.read_line(s_idx, ratio, kept, seed_idx, gamma, level=level,
                                            **rc)
            # N_S = H_i/(S_i d) with the nominal H_i (runner), so N_c maps back to a spacing
            # with that same H_i: S_c/d = (H_i/d)/N_c (the measured H_i is 1-4 % lower)
            H_d = geo["H_i"] / geo["d"]
            # Transition estimate and each seed's bracket.
            t = refine.transition(s_idx, ratio, seed_idx, gamma, n_boot, level, rng_seed)
            res["tr"][i, j], res["tr_lo"][i, j], res["tr_hi"][i, j] = t["S_c"], t["lo"], t["hi"]
            res["tr_bound_value"][i, j] = t["bound_value"]
            text["tr_bound"][i, j], text["tr_reason"][i, j] = t["bound"], t["reason"]
            for k in ("n_seeds", "n_bracketed", "n_non_monotone"):
                ints[k][i, j] = t[k]
            for m, sd in enumerate(seeds):
                b = t["brackets"].get(sd, {"lo": np.nan, "hi": np.nan, "kind": "not run"})
                seed_lo[i, j, m], seed_hi[i, j, m], seed_kind[i, j, m] = b["lo"], b["hi"], b[
                    "kind"]
            br = seed_kind[i, j] == "bracket"
            if br.any():
                res["env_lo"][i, j] = np.nanmin(seed_lo[i, j][br])
                res["env_hi"][i, j] = np.nanmax(seed_hi[i, j][br])
            # Appendix A, kept inside the sampled spacings.
            r = fit.critical_spacing(N_S, ratio, H_d, gamma, min_points, group=s_idx)
            lo_q, hi_q = fit.bootstrap(N_S, ratio, seed_idx, H_d, gamma, n_boot, rng_seed,
                                       level=level, group=s_idx, min_points=min_points)
            S_min = float(s_idx[ok].min()) if ok.any() else np.nan
            S_max = float(s_idx[ok].max()) if ok.any() else np.nan
            S_fit = r["S_c_over_d"]
            if np.isfinite(S_fit) and not S_min <= S_fit <= S_max:
                below = S_fit < S_min
                r["reason"] = (f"the fit's S_c = {S_fit:.3g} d lies "
                               f"{'below the smallest' if below else 'above the largest'} "
                               f"sampled spacing ({S_min if below else S_max:g} d): "
                               "an extrapolation past the data, reported as a bound")
                text["fit_bound"][i, j] = "<" if below else ">"
                res["fit_bound_value"][i, j] = S_min if below else S_max
                r["S_c_over_d"] = r["S_c_over_d_sigma"] = np.nan
                lo_q = hi_q = np.nan
            for k in names:
                res[k][i, j] = r[k]
            ints["n_points"][i, j], text["reason"][i, j] = r["n_points"], r["reason"]
            res["boot_lo"][i, j], res["boot_hi"][i, j] = lo_q, hi_q
            ints["in_bracket"][i, j] = int(bool(
                res["env_lo"][i, j] <= r["S_c_over_d"] <= res["env_hi"][i, j]))
    th = theory.critical_spacing(mus[:, None], Bs[None, :], geo["rho_g"], geo["g"], geo["H_i"],
                                 geo["R_mold"], geo["h"], phi_rlp)
    d = geo["d"]
    dims = ("mu", "B")

    def v(x, units, long):
        return (dims, np.asarray(x), {"units": units, "long_name": long})

    lev = f"{100 * level:g} %"

    def interval(name, lo, hi, what, names=None):
        names = names or (f"{name}_lo_over_d", f"{name}_hi_over_d")
        return {n: v(x, "1", f"{end} end of the {lev} seed-bootstrap interval of {what}")
                for n, x, end in zip(names, (lo, hi), ("lower", "upper"), strict=True)}

    def bound(name, kind, value, what):
        return {f"{name}_bound": v(kind.astype(str), "", f"'<' or '>': {what} is only "
                                   "bounded (its value is NaN)"),
                f"{name}_bound_over_d": v(value, "1", f"the bound on {what} / d")}

    ds = xr.Dataset(
        {
            "S_c_transition_over_d": v(res["tr"], "1", "critical spacing / d: mean over seeds "
                                       "of each seed's standing-to-collapsed bracket midpoint"),
            **interval("S_c_transition", res["tr_lo"], res["tr_hi"], "S_c_transition / d"),
            **bound("S_c_transition", text["tr_bound"], res["tr_bound_value"],
                    "the transition S_c"),
            "S_c_transition_reason": v(text["tr_reason"].astype(str), "",
                                       "why S_c_transition is NaN or has no interval"),
            "n_seeds": v(ints["n_seeds"], "1", "seeds with finished runs"),
            "n_seeds_bracketed": v(ints["n_bracketed"], "1", "seeds whose switch from "
                                   "standing to collapsed lies inside the sampled spacings"),
            "n_seeds_non_monotone": v(ints["n_non_monotone"], "1", "seeds that stand again "
                                      "above a spacing where they collapsed"),
            "seed_bracket_lo_over_d": (dims + ("seed",), seed_lo, {
                "units": "1", "long_name": "largest standing spacing below the seed's first "
                "collapsed one / d"}),
            "seed_bracket_hi_over_d": (dims + ("seed",), seed_hi, {
                "units": "1", "long_name": "smallest collapsed spacing of the seed / d"}),
            "seed_bracket_kind": (dims + ("seed",), seed_kind.astype(str), {
                "long_name": "bracket | all_stand | all_fall | not run"}),
            "S_c_over_d": v(res["S_c_over_d"], "1", "critical spacing / d (Appendix-A fit; NaN "
                            "outside the sampled spacings)"),
            "S_c": v(res["S_c_over_d"] * d, "m", "critical spacing (Appendix-A fit)"),
            "S_c_over_d_sigma": v(res["S_c_over_d_sigma"], "1", "1-sigma fit error of S_c/d"),
            "S_c_sigma": v(res["S_c_over_d_sigma"] * d, "m", "1-sigma fit error of S_c"),
            **interval("S_c", res["boot_lo"], res["boot_hi"], "the Appendix-A S_c/d",
                       names=("S_c_over_d_boot_lo", "S_c_over_d_boot_hi")),
            **bound("S_c", text["fit_bound"], res["fit_bound_value"],
                    "the Appendix-A S_c (outside the sampled spacings)"),
            "S_c_in_bracket": v(ints["in_bracket"], "1", "1 if the Appendix-A S_c lies where "
                                "the seeds switch from standing to collapsed"),
            "bracket_lo_over_d": v(res["env_lo"], "1", "smallest seed bracket end: the seeds "
                                   "switch between bracket_lo and bracket_hi"),
            "bracket_hi_over_d": v(res["env_hi"], "1", "largest seed bracket end"),
            "slope": v(res["slope"], "1", "fitted d(H_f/H_i)/dN_S on the collapsed branch"),
            "slope_H_over_d": v(res["slope_H_over_d"], "1",
                                "fitted d(H_f/d)/dN_S (paper: ~ S_c/d)"),
            "intercept": v(res["intercept"], "1", "fitted H_f/H_i at N_S = 0"),
            "n_points": v(ints["n_points"], "1", "collapsed points used in the fit"),
            "fit_reason": v(text["reason"].astype(str), "", "why S_c is NaN (empty if fitted)"),
            "alpha": ("mu", np.degrees(th["alpha"][:, 0]), {"units": "degree",
                                                           "long_name": "arctan(mu)"}),
            "theory_S_c_f_over_d": v(np.broadcast_to(th["S_c_f_over_d"], (len(mus), len(Bs))),
                                     "1", "theory friction branch 3 sin(alpha)"),
            "theory_S_c_B_over_d": v(th["S_c_B_over_d"], "1",
                                     "theory bending branch (2 sin a + 1)/(1 + 2 beta_he)"),
            "theory_S_c_over_d": v(th["S_c_over_d"], "1", "theory S_c/d = max of branches"),
            "beta_he": v(np.broadcast_to(th["beta_he"], (len(mus), len(Bs))), "1",
                         "hydroelastic scale"),
            "theory_branch": v(th["branch"].astype(str), "", "controlling theory branch"),
        },
        coords={"mu": heights["mu"], "B": heights["B"], "seed": heights["seed"]},
    )
    ds = ds.assign(reading.variables(lines, mus, Bs, level, rc["keep"], seeds))
    ds = ds.assign(reading.measured_alpha(repose, mus, Bs, geo, phi_rlp, level))
    for k, v_ in rc.items():
        ds.attrs[f"reading_{k}"] = v_
    for k, units in (("d", "m"), ("R_mold", "m"), ("H_i", "m"), ("h", "m"), ("rho_g", "kg m-3"),
                     ("g", "m s-2")):
        ds.attrs[f"theory_{k}"] = geo[k]
        ds.attrs[f"theory_{k}_units"] = units
    ds.attrs["theory_phi_rlp"] = phi_rlp
    ds.attrs["gamma"] = gamma
    ds.attrs["level"] = level
    # the intervals are one bootstrap draw: its size and rng seed make them reproducible
    ds.attrs["n_boot"] = n_boot
    ds.attrs["bootstrap_rng_seed"] = rng_seed
    for k in ("package_version", "lammps_version", "config_hash"):
        ds.attrs[k] = heights.attrs.get(k, "")
    ds.attrs.update({k: v for k, v in provenance.attrs().items() if k != "lammps_version"})
    return ds

"""Assemble run records into one dataset with dims (mu, B, S_i, seed); fit S_c per (mu, B).

Each record's coordinates come from its own parameters. A grid point without a record is
NaN with status 'not run'; a failed run is NaN with its record's 'failed: ...' status,
never a crash. Provenance travels as attributes.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import xarray as xr

from . import __version__, cf, fit, params, provenance, record, theory

# Per-run scalars carried into heights.nc (units and long names from the run record).
VARS = {k: record.SCALARS[k] for k in (
    "H_f", "H_i", "H_f_over_H_i", "n_remaining", "n_grains", "N_S", "wall_time",
    "core_seconds", "steps", "dt", "max_bond_strain", "max_overlap_over_d",
    "max_overlap_over_d_run", "final_ke_per_grain", "lost_atoms", "pour_wall_time",
    "cpu_seconds", "pour_cpu_seconds")}
GEOMETRY = ("d", "H_i", "R_mold", "h", "rho_g", "g", "E_g", "E_l")


def config_hash(cfg: dict) -> str:
    return hashlib.sha256(json.dumps(cfg, sort_keys=True, default=str).encode()).hexdigest()[:16]


def coordinates(ds: xr.Dataset) -> dict:
    """A record's place in heights.nc, from its own parameters: (mu, B, S_i, seed).

    A rigid ring does not bend: its columns are gathered at B = infinity (the theory then
    gets beta_he = 0)."""
    p = record.params_of(ds)
    B = np.inf if ds.attrs.get("scene") == "rigid_rings" else float(p["B"])
    return {"mu": float(p["mu"]), "B": B, "S_i": float(p["S_i"]), "seed": int(p["seed"])}


def gather(record_paths: list[str | Path], cfg: dict | None = None,
           refine_state: dict | None = None) -> xr.Dataset:
    """Records -> one dataset with dims (mu, B, S_i, seed), coordinates from each record.

    Grid points with no record are NaN with status 'not run'; a failed run keeps its
    record's 'failed: ...' status and NaN values. Two records of the same point are an
    error (they would hide one another). ``refine_state`` (the last refinement round's
    state) adds each run's round and how each seed's chain ended."""
    recs = [record.read(Path(path)) for path in record_paths]
    at = [coordinates(ds) for ds in recs]
    dims = ("mu", "B", "S_i", "seed")
    coords = {k: np.unique([c[k] for c in at]) for k in dims}
    shape = tuple(len(coords[k]) for k in dims)
    data = {k: np.full(shape, np.nan) for k in VARS}
    status = np.full(shape, "not run", dtype=object)
    run_ids = np.full(shape, "", dtype=object)
    geometry: dict = {}
    lammps_versions: set = set()
    for ds, c, path in zip(recs, at, record_paths, strict=True):
        idx = tuple(int(np.searchsorted(coords[k], c[k])) for k in dims)
        if run_ids[idx]:
            raise ValueError(f"two records at {c}: {run_ids[idx]} and {path}")
        run_ids[idx] = str(ds.attrs.get("run_id", Path(path).parent.name))
        status[idx] = ds.attrs.get("status", "unknown")
        lammps_versions.add(str(ds.attrs.get("lammps_version", "")))
        for k in VARS:
            if k in ds:
                data[k][idx] = float(ds[k])
        if not geometry:
            p = record.params_of(ds)
            geometry = {k: float(p[k]) for k in GEOMETRY if k in p}
    out = xr.Dataset(
        {k: (dims, v, {"units": VARS[k][0], "long_name": VARS[k][1]}) for k, v in data.items()},
        coords={
            "mu": ("mu", coords["mu"], {"units": "1", "long_name": "sliding friction mu_s"}),
            "B": ("B", coords["B"], {"units": "J", "long_name": "loop bending coefficient"}),
            "S_i": ("S_i", coords["S_i"], {"units": "1", "long_name": cf.S_I_LONG_NAME}),
            "seed": ("seed", coords["seed"], {"units": "1", "long_name": "packing seed"}),
        },
    )
    out["status"] = (dims, status.astype(str), {"long_name": "run status"})
    out["run_id"] = (dims, run_ids.astype(str), {"long_name": "run id ('' where not run)"})
    if "d" in geometry:
        out = out.assign_coords(S_i_m=("S_i", coords["S_i"] * geometry["d"],
                                       {"units": "m", "long_name": "initial loop spacing"}))
    out.attrs.update({f"geometry_{k}": v for k, v in geometry.items()})
    # attributes cannot carry units: each geometry value names its own beside it
    out.attrs.update({f"geometry_{k}_units": params.PHYSICS[k].units for k in geometry})
    out.attrs["package_version"] = __version__
    out.attrs.update(provenance.attrs())
    out.attrs["lammps_version"] = ",".join(sorted(v for v in lammps_versions if v))
    out.attrs["config_hash"] = config_hash(cfg or {})
    out.attrs["config"] = json.dumps(cfg or {}, sort_keys=True, default=str)
    out.attrs["n_runs_ok"] = int((status == "ok").sum())
    out.attrs["n_runs"] = len(recs)
    rounds = np.full(shape, -1)
    if refine_state is None:
        rounds[status != "not run"] = 0
    else:
        by_id = {r["run_id"]: int(r["round"]) for r in refine_state["runs"]}
        for idx in zip(*np.nonzero(run_ids != ""), strict=True):
            rounds[idx] = by_id[run_ids[idx]]
        ends = np.full((len(coords["mu"]), len(coords["B"]), len(coords["seed"])), "",
                       dtype=object)
        for c in refine_state["chains"]:
            # a rigid-ring chain has no B (its scene does not sweep it): gathered at B = inf
            cB = np.inf if c["B"] is None else c["B"]
            i = (int(np.searchsorted(coords["mu"], c["mu"])),
                 int(np.searchsorted(coords["B"], cB)),
                 int(np.searchsorted(coords["seed"], c["seed"])))
            ends[i] = c["end"]
        out["chain_end"] = (("mu", "B", "seed"), ends.astype(str),
                            {"long_name": "how the seed's refinement chain ended"})
        out.attrs["refine_tolerance_d"] = refine_state["tolerance"]
        out.attrs["refine_max_rounds"] = refine_state["max_rounds"]
        out.attrs["refine_rounds_run"] = int(refine_state["round"])
    out["round"] = (dims, rounds, {"units": "1", "long_name": "refinement round the run came "
                                   "from (0: the start grid; -1: not run)"})
    out.attrs["refined"] = int(refine_state is not None)
    return out


# Fill of each non-float variable where a pass has no run (gather's own fills).
_MERGE_FILL = {"status": "not run", "run_id": "", "chain_end": "", "round": -1}
_MERGE_SAME = ("refine_tolerance_d", "refine_max_rounds", "refined")


def merge(passes: list[xr.Dataset], sources: list[str]) -> xr.Dataset:
    """Several passes' heights.nc (one study split into runs of its grid, e.g. a few mu
    lines per session) -> one dataset, as if gathered at once.

    The passes must be one physical study: the same geometry attributes and refinement
    settings; a grid point run in two passes is an error (one would hide the other). Each
    pass's provenance is kept in the ``passes`` attribute (JSON, with ``sources``)."""
    if not passes or len(passes) != len(sources):
        raise ValueError("merge: give one source name per pass, and at least one pass")
    def values(ds):  # the geometry's values (their units attributes came later)
        return {k: v for k, v in ds.attrs.items()
                if k.startswith("geometry_") and not k.endswith("_units")}

    geo = values(passes[0])
    for ds, src in zip(passes[1:], sources[1:], strict=True):
        other = values(ds)
        if other != geo:
            diff = sorted(k for k in geo.keys() | other.keys() if geo.get(k) != other.get(k))
            raise ValueError(f"merge: {src} is another study than {sources[0]}: "
                             f"{', '.join(diff)} differ")
        for k in _MERGE_SAME:
            if ds.attrs.get(k) != passes[0].attrs.get(k):
                raise ValueError(f"merge: {src} has {k} = {ds.attrs.get(k)}, "
                                 f"{sources[0]} {passes[0].attrs.get(k)}")
    dims = ("mu", "B", "S_i", "seed")
    coords = {k: np.unique(np.concatenate([ds[k].values for ds in passes])) for k in dims}
    full = [ds.reindex(coords, fill_value={**_MERGE_FILL, **{v: np.nan for v in ds.data_vars
                                                             if v not in _MERGE_FILL}})
            for ds in passes]
    ran = [ds["run_id"].values != "" for ds in full]
    both = np.sum(ran, axis=0) > 1
    if both.any():
        idx = tuple(int(i[0]) for i in np.nonzero(both))
        where = {k: coords[k][i].item() for k, i in zip(dims, idx, strict=True)}
        raise ValueError(f"merge: two passes ran the grid point {where}")
    out = full[0].copy(deep=True)
    for v in out.data_vars:
        # fixed-width strings would cut a longer one of another pass: combine as objects
        vals = out[v].values.astype(object) if out[v].dtype.kind == "U" else out[v].values
        for ds, mask in zip(full[1:], ran[1:], strict=True):
            take = ds[v].values != "" if v == "chain_end" else mask
            vals[take] = ds[v].values[take]
        out[v] = (out[v].dims, vals.astype(str) if vals.dtype == object else vals,
                  out[v].attrs)
    if "geometry_d" in geo:
        out = out.assign_coords(S_i_m=("S_i", coords["S_i"] * geo["geometry_d"],
                                       passes[0]["S_i_m"].attrs))
    out.attrs = dict(passes[0].attrs)
    out.attrs["n_runs"] = int((out["run_id"].values != "").sum())
    out.attrs["n_runs_ok"] = int((out["status"].values == "ok").sum())
    if "refine_rounds_run" in out.attrs:
        out.attrs["refine_rounds_run"] = int(max(ds.attrs["refine_rounds_run"]
                                                 for ds in passes))
    # the runs' LAMMPS; the merging code's own version and commit (each pass's are in
    # ``passes``)
    out.attrs["lammps_version"] = ",".join(sorted(
        {v for ds in passes for v in str(ds.attrs.get("lammps_version", "")).split(",") if v}))
    out.attrs["package_version"] = __version__
    out.attrs["config_hash"] = config_hash([ds.attrs.get("config_hash", "") for ds in passes])
    out.attrs["passes"] = json.dumps([
        {"source": src, **{k: ds.attrs.get(k, "") for k in (
            "config_hash", "git_commit", "package_version", "lammps_version", "n_runs")},
         "mu": ds["mu"].values.tolist(), "B": ds["B"].values.tolist()}
        for ds, src in zip(passes, sources, strict=True)], default=int)
    out.attrs["config"] = json.dumps([json.loads(ds.attrs.get("config", "{}"))
                                      for ds in passes], sort_keys=True)
    out.attrs.update({k: v for k, v in provenance.attrs().items() if k != "lammps_version"})
    return out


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


def write_netcdf(ds: xr.Dataset, path) -> None:
    record.write(ds, path)


def _estimate_cell(v: float, lo: float, hi: float, bound: str, bval: float) -> str:
    if bound:
        return f"{bound} {bval:.2f}"
    if not np.isfinite(v):
        return "n/a"
    return f"{v:.2f} [{lo:.2f}, {hi:.2f}]" if np.isfinite(lo) else f"{v:.2f}"


def _row(c: xr.Dataset, h: xr.Dataset) -> dict:
    """One (mu, B) of critical_spacing.nc and heights.nc as the tables' cells: both
    estimates (value [interval] or bound), the transition's parts, the theory, the runs."""
    f = {k: float(c[k]) for k in ("S_c_transition_over_d", "S_c_transition_lo_over_d",
                                  "S_c_transition_hi_over_d", "S_c_transition_bound_over_d",
                                  "S_c_over_d", "S_c_over_d_boot_lo", "S_c_over_d_boot_hi",
                                  "S_c_bound_over_d", "theory_S_c_over_d")}
    tr = (f["S_c_transition_over_d"], f["S_c_transition_lo_over_d"],
          f["S_c_transition_hi_over_d"], str(c["S_c_transition_bound"].values),
          f["S_c_transition_bound_over_d"])
    return {"transition": tr, "tr": _estimate_cell(*tr),
            "app": _estimate_cell(f["S_c_over_d"], f["S_c_over_d_boot_lo"],
                                  f["S_c_over_d_boot_hi"], str(c["S_c_bound"].values),
                                  f["S_c_bound_over_d"]),
            "half": (tr[2] - tr[1]) / 2, "theory": f["theory_S_c_over_d"],
            "theory_cell": f"{f['theory_S_c_over_d']:.2f} ({str(c['theory_branch'].values)})",
            "alpha": float(c["alpha"]), "n_ok": int((h["status"].values == "ok").sum())}


def critical_table(crit: xr.Dataset, heights: xr.Dataset) -> str:
    """critical_spacing.nc as a markdown table (docs/critical_spacing.md's): per (mu, B)
    both estimates with their intervals or bounds, the theory and its branch, and the runs
    behind them."""
    lev = f"{100 * float(crit.attrs.get('level', 0.9)):g} %"
    rows = [f"| μ | α (°) | transition S_c/d [{lev}] | half-width | seeds bracketed "
            f"(non-monotone) | Appendix A S_c/d [{lev}] | in bracket | theory S_c/d (branch) "
            "| runs |", "|---|---|---|---|---|---|---|---|---|"]
    for mu in crit["mu"].values:
        for B in crit["B"].values:
            c = crit.sel(mu=mu, B=B)
            r = _row(c, heights.sel(mu=mu, B=B))
            half = r["half"]
            label = f"{mu:g}" if len(crit["B"]) == 1 else f"{mu:g}, B = {B:g} J"
            rows.append(
                f"| {label} | {r['alpha']:.1f} | {r['tr']} | "
                f"{f'{half:.3f}' if np.isfinite(half) else '–'} | "
                f"{int(c['n_seeds_bracketed'])} of {int(c['n_seeds'])} "
                f"({int(c['n_seeds_non_monotone'])}) | {r['app']} | "
                f"{'yes' if int(c['S_c_in_bracket']) else 'no'} | {r['theory_cell']} | "
                f"{r['n_ok']} |")
    return "\n".join(rows) + "\n"


def _versus_theory(v: float, lo: float, hi: float, bound: str, bval: float, th: float) -> str:
    """The simulated S_c minus the theory's, with its interval; a bound as what it implies."""
    if bound:
        gap = th - bval if bound == "<" else bval - th
        side = "below" if bound == "<" else "above"
        return ("theory inside the bound" if gap < 0
                else f"{side} theory by more than {gap:.2f}")
    if not np.isfinite(v):
        return "n/a"
    ends = f" [{lo - th:+.2f}, {hi - th:+.2f}]" if np.isfinite(lo) else ""
    return f"{v - th:+.2f}{ends}"


def map_table(pairs: list[tuple[xr.Dataset, xr.Dataset]]) -> str:
    """S_c over (mu, B, rho_g) from several (critical_spacing, heights) datasets (the main
    study and the beta_he sweep): per line its B/rho and 1/beta_he, both estimates with
    their intervals or bounds, the theory and its branch, and the transition S_c minus the
    theory's (its interval is the estimate's: the theory has none)."""
    lev = f"{100 * float(pairs[0][0].attrs.get('level', 0.9)):g} %"
    rows = [f"| ρ_g (kg/m³) | B (J) | B/ρ (J m³/kg) | 1/β_he | μ | α (°) | transition S_c/d "
            f"[{lev}] | Appendix A S_c/d [{lev}] | theory S_c/d (branch) | transition − "
            "theory | runs |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for crit, heights in pairs:
        rho = float(crit.attrs["theory_rho_g"])
        for B in crit["B"].values:
            for mu in crit["mu"].values:
                c = crit.sel(mu=mu, B=B)
                r = _row(c, heights.sel(mu=mu, B=B))
                rows.append(
                    f"| {rho:g} | {B:.3g} | {B / rho:.2g} | {1 / float(c['beta_he']):.3g} | "
                    f"{mu:g} | {r['alpha']:.1f} | {r['tr']} | {r['app']} | "
                    f"{r['theory_cell']} | {_versus_theory(*r['transition'], r['theory'])} | "
                    f"{r['n_ok']} |")
    return "\n".join(rows) + "\n"

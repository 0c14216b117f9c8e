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

from . import __version__, fit, provenance, record, theory

# Per-run scalars carried into heights.nc (units and long names from the run record).
VARS = {k: record.SCALARS[k] for k in (
    "H_f", "H_i", "H_f_over_H_i", "n_remaining", "n_grains", "N_S", "wall_time",
    "core_seconds", "steps", "dt", "max_bond_strain", "max_overlap_over_d",
    "max_overlap_over_d_run", "final_ke_per_grain", "lost_atoms")}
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


def gather(record_paths: list[str | Path], cfg: dict | None = None) -> xr.Dataset:
    """Records -> one dataset with dims (mu, B, S_i, seed), coordinates from each record.

    Grid points with no record are NaN with status 'not run'; a failed run keeps its
    record's 'failed: ...' status and NaN values. Two records of the same point are an
    error (they would hide one another)."""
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
            "S_i": ("S_i", coords["S_i"], {"units": "d",
                                           "long_name": "initial loop spacing / grain diameter"}),
            "seed": ("seed", coords["seed"], {"units": "1", "long_name": "packing seed"}),
        },
    )
    out["status"] = (dims, status.astype(str), {"long_name": "run status"})
    out["run_id"] = (dims, run_ids.astype(str), {"long_name": "run id ('' where not run)"})
    if "d" in geometry:
        out = out.assign_coords(S_i_m=("S_i", coords["S_i"] * geometry["d"],
                                       {"units": "m", "long_name": "initial loop spacing"}))
    out.attrs.update({f"geometry_{k}": v for k, v in geometry.items()})
    out.attrs["package_version"] = __version__
    out.attrs.update(provenance.attrs())
    out.attrs["lammps_version"] = ",".join(sorted(v for v in lammps_versions if v))
    out.attrs["config_hash"] = config_hash(cfg or {})
    out.attrs["config"] = json.dumps(cfg or {}, sort_keys=True, default=str)
    out.attrs["n_runs_ok"] = int((status == "ok").sum())
    out.attrs["n_runs"] = len(recs)
    return out


def fit_all(heights: xr.Dataset, gamma: float = 0.9, min_points: int = fit.MIN_POINTS,
            n_boot: int = 400, phi_rlp: float = theory.PHI_RLP) -> xr.Dataset:
    """Per (mu, B): Appendix-A fit, seed bootstrap, and the theory with the runs' geometry."""
    geo = {k: heights.attrs[f"geometry_{k}"] for k in GEOMETRY if f"geometry_{k}" in heights.attrs}
    mus, Bs = heights["mu"].values, heights["B"].values
    names = ["S_c_over_d", "S_c_over_d_sigma", "slope", "slope_H_over_d", "intercept"]
    res = {k: np.full((len(mus), len(Bs)), np.nan) for k in names + ["boot_lo", "boot_hi"]}
    npts = np.zeros((len(mus), len(Bs)), int)
    reason = np.full((len(mus), len(Bs)), "", dtype=object)
    for i, mu in enumerate(mus):
        for j, B in enumerate(Bs):
            sub = heights.sel(mu=mu, B=B)
            ratio = sub["H_f_over_H_i"].values.ravel()
            N_S = sub["N_S"].values.ravel()
            seed_idx = np.broadcast_to(sub["seed"].values, sub["N_S"].shape).ravel()
            s_idx = np.broadcast_to(sub["S_i"].values[:, None], sub["N_S"].shape).ravel()
            H_d = float(np.nanmean(sub["H_i"].values)) / geo["d"] if np.isfinite(
                sub["H_i"].values).any() else np.nan
            r = fit.critical_spacing(N_S, ratio, H_d, gamma, min_points, group=s_idx)
            for k in names:
                res[k][i, j] = r[k]
            npts[i, j], reason[i, j] = r["n_points"], r["reason"]
            res["boot_lo"][i, j], res["boot_hi"][i, j] = fit.bootstrap(
                N_S, ratio, seed_idx, H_d, gamma, n_boot, group=s_idx, min_points=min_points)
    th = theory.critical_spacing(mus[:, None], Bs[None, :], geo["rho_g"], geo["g"], geo["H_i"],
                                 geo["R_mold"], geo["h"], phi_rlp)
    d = geo["d"]
    dims = ("mu", "B")

    def v(x, units, long):
        return (dims, np.asarray(x), {"units": units, "long_name": long})

    ds = xr.Dataset(
        {
            "S_c_over_d": v(res["S_c_over_d"], "1", "critical spacing / d (Appendix-A fit)"),
            "S_c": v(res["S_c_over_d"] * d, "m", "critical spacing"),
            "S_c_over_d_sigma": v(res["S_c_over_d_sigma"], "1", "1-sigma fit error of S_c/d"),
            "S_c_sigma": v(res["S_c_over_d_sigma"] * d, "m", "1-sigma fit error of S_c"),
            "S_c_over_d_boot_lo": v(res["boot_lo"], "1", "seed-bootstrap 16th percentile S_c/d"),
            "S_c_over_d_boot_hi": v(res["boot_hi"], "1", "seed-bootstrap 84th percentile S_c/d"),
            "slope": v(res["slope"], "1", "fitted d(H_f/H_i)/dN_S on the collapsed branch"),
            "slope_H_over_d": v(res["slope_H_over_d"], "1",
                                "fitted d(H_f/d)/dN_S (paper: ~ S_c/d)"),
            "intercept": v(res["intercept"], "1", "fitted H_f/H_i at N_S = 0"),
            "n_points": v(npts, "1", "collapsed points used in the fit"),
            "fit_reason": v(reason.astype(str), "", "why S_c is NaN (empty if fitted)"),
            "S_c_in_sampled_range": v(
                ((res["S_c_over_d"] >= float(heights["S_i"].min()))
                 & (res["S_c_over_d"] <= float(heights["S_i"].max()))).astype(int), "1",
                "1 if S_c lies within the sampled S_i (0: extrapolated beyond the grid)"),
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
        coords={"mu": heights["mu"], "B": heights["B"]},
    )
    for k, units in (("d", "m"), ("R_mold", "m"), ("H_i", "m"), ("h", "m"), ("rho_g", "kg m-3"),
                     ("g", "m s-2")):
        ds.attrs[f"theory_{k}"] = geo[k]
        ds.attrs[f"theory_{k}_units"] = units
    ds.attrs["theory_phi_rlp"] = phi_rlp
    ds.attrs["gamma"] = gamma
    for k in ("package_version", "lammps_version", "config_hash"):
        ds.attrs[k] = heights.attrs.get(k, "")
    ds.attrs.update({k: v for k, v in provenance.attrs().items() if k != "lammps_version"})
    return ds


def write_netcdf(ds: xr.Dataset, path) -> None:
    record.write(ds, path)

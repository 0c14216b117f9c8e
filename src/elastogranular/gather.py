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

from . import __version__, cf, params, provenance, record

# Per-run scalars carried into heights.nc (units and long names from the run record).
VARS = {k: record.SCALARS[k] for k in (
    "H_f", "H_i", "H_f_over_H_i", "n_remaining", "n_grains", "N_S", "wall_time",
    "core_seconds", "steps", "dt", "max_bond_strain", "max_overlap_over_d",
    "max_overlap_over_d_run", "final_ke_per_grain", "lost_atoms", "pour_wall_time",
    "cpu_seconds", "pour_cpu_seconds", "fate_stopped")}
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
    return _with_rounds(out, coords, shape, status, run_ids, refine_state)


def _with_rounds(out: xr.Dataset, coords: dict, shape: tuple, status: np.ndarray,
                 run_ids: np.ndarray, refine_state: dict | None) -> xr.Dataset:
    """Each run's refinement round and, for a refined study, how each seed's chain ended
    and the refinement's settings."""
    dims = ("mu", "B", "S_i", "seed")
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


def _geometry(ds: xr.Dataset) -> dict:
    """A heights.nc's geometry values (their units attributes came later)."""
    return {k: v for k, v in ds.attrs.items()
            if k.startswith("geometry_") and not k.endswith("_units")}


def _check_one_study(passes: list[xr.Dataset], sources: list[str]) -> None:
    geo = _geometry(passes[0])
    for ds, src in zip(passes[1:], sources[1:], strict=True):
        other = _geometry(ds)
        if other != geo:
            diff = sorted(k for k in geo.keys() | other.keys() if geo.get(k) != other.get(k))
            raise ValueError(f"merge: {src} is another study than {sources[0]}: "
                             f"{', '.join(diff)} differ")
        for k in _MERGE_SAME:
            if ds.attrs.get(k) != passes[0].attrs.get(k):
                raise ValueError(f"merge: {src} has {k} = {ds.attrs.get(k)}, "
                                 f"{sources[0]} {passes[0].attrs.get(k)}")


def _combine(passes: list[xr.Dataset]) -> tuple[xr.Dataset, dict]:
    """The passes on their joint grid, each grid point from the one pass that ran it."""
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
    return out, coords


def _merged_attrs(out: xr.Dataset, passes: list[xr.Dataset], sources: list[str]) -> dict:
    """The merge's attributes: the first pass's, its counts, and each pass's provenance."""
    attrs = dict(passes[0].attrs)
    attrs["n_runs"] = int((out["run_id"].values != "").sum())
    attrs["n_runs_ok"] = int((out["status"].values == "ok").sum())
    if "refine_rounds_run" in attrs:
        attrs["refine_rounds_run"] = int(max(ds.attrs["refine_rounds_run"] for ds in passes))
    # the runs' LAMMPS; the merging code's own version and commit (each pass's are in
    # ``passes``)
    attrs["lammps_version"] = ",".join(sorted(
        {v for ds in passes for v in str(ds.attrs.get("lammps_version", "")).split(",") if v}))
    attrs["package_version"] = __version__
    attrs["config_hash"] = config_hash([ds.attrs.get("config_hash", "") for ds in passes])
    attrs["passes"] = json.dumps([
        {"source": src, **{k: ds.attrs.get(k, "") for k in (
            "config_hash", "git_commit", "package_version", "lammps_version", "n_runs")},
         "mu": ds["mu"].values.tolist(), "B": ds["B"].values.tolist()}
        for ds, src in zip(passes, sources, strict=True)], default=int)
    attrs["config"] = json.dumps([json.loads(ds.attrs.get("config", "{}"))
                                  for ds in passes], sort_keys=True)
    attrs.update({k: v for k, v in provenance.attrs().items() if k != "lammps_version"})
    return attrs


def merge(passes: list[xr.Dataset], sources: list[str]) -> xr.Dataset:
    """Several passes' heights.nc (one study split into runs of its grid, e.g. a few mu
    lines per session) -> one dataset, as if gathered at once.

    The passes must be one physical study: the same geometry attributes and refinement
    settings; a grid point run in two passes is an error (one would hide the other). Each
    pass's provenance is kept in the ``passes`` attribute (JSON, with ``sources``)."""
    if not passes or len(passes) != len(sources):
        raise ValueError("merge: give one source name per pass, and at least one pass")
    _check_one_study(passes, sources)
    out, coords = _combine(passes)
    geo = _geometry(passes[0])
    if "geometry_d" in geo:
        out = out.assign_coords(S_i_m=("S_i", coords["S_i"] * geo["geometry_d"],
                                       passes[0]["S_i_m"].attrs))
    out.attrs = _merged_attrs(out, passes, sources)
    return out


def write_netcdf(ds: xr.Dataset, path) -> None:
    record.write(ds, path)



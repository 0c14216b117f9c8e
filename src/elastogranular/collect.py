"""What every side study's dataset shares: its records' sweep rows and its provenance.

Each kind's own dataset function (kinds/<name>.py) takes record paths (and what the
workflow knows of them) and returns an xarray Dataset with units, long names and
provenance; cli ``collect`` writes it.
"""

from __future__ import annotations

import json

import xarray as xr

from . import __version__, provenance, record


def record_rows(recs: list[xr.Dataset]) -> list[dict]:
    """Each record's run id and sweep values, from its own parameters."""
    out = []
    for ds in recs:
        p = record.params_of(ds)
        out.append({"run_id": str(ds.attrs.get("run_id", "")), "mu": float(p["mu"]),
                    "B": float(p["B"]), "S_i": float(p["S_i"]), "seed": int(p["seed"]),
                    **{k: float(p[k]) for k in GEOMETRY}})
    return out


# the geometry each row carries (a loop_bending study varies it)
GEOMETRY = ("H_i", "R_mold", "d", "h")


def dataset_provenance(ds: xr.Dataset, recs: list[xr.Dataset], cfg: dict | None) -> xr.Dataset:
    ds.attrs["package_version"] = __version__
    ds.attrs.update(provenance.attrs())
    ds.attrs["lammps_version"] = ",".join(sorted({str(r.attrs.get("lammps_version", ""))
                                                  for r in recs}))
    ds.attrs["config"] = json.dumps(cfg or {}, sort_keys=True, default=str)
    ds.attrs["n_runs"] = len(recs)
    ds.attrs["n_runs_ok"] = sum(r.attrs.get("status") == "ok" for r in recs)
    if recs:
        p = record.params_of(recs[0])
        for k in ("d", "R_mold", "H_i", "h", "E_g", "E_g_scale", "lift_speed", "mu_r_ratio"):
            if k in p:
                ds.attrs[f"param_{k}"] = p[k]
    return ds

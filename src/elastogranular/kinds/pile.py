"""The pile: no loops, the grains slump into a heap; its angle of repose per (mu, seed)
(the measured alpha the S_c fits compare at, fit.measured_alpha)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from .. import record, theory
from ..collect import dataset_provenance, record_rows
from . import MORE_SEEDS_REF, Figure, Kind, block_schema, mu_list, overrides, seeds


def repose(paths: list[str | Path], cfg: dict | None = None) -> xr.Dataset:
    """Angle of repose per (mu, seed), with arctan(mu) (what the theory assumes)."""
    recs = [record.read(p) for p in paths]  # each record read once
    rows = record_rows(recs)
    mus = np.unique([float(r["mu"]) for r in rows])
    seeds = np.unique([int(r["seed"]) for r in rows])
    alpha = np.full((len(mus), len(seeds)), np.nan)
    sigma, apex = alpha.copy(), alpha.copy()
    status = np.full(alpha.shape, "missing", dtype=object)
    for r, ds in zip(rows, recs, strict=True):
        i, j = np.searchsorted(mus, float(r["mu"])), np.searchsorted(seeds, int(r["seed"]))
        status[i, j] = ds.attrs["status"]
        if ds.attrs["status"] == "ok":
            alpha[i, j] = float(ds["repose_angle"])
            sigma[i, j] = float(ds["repose_angle_sigma"])
            apex[i, j] = float(ds["heap_apex"])
    out = xr.Dataset(
        {"repose_angle": (("mu", "seed"), alpha, {"units": "degree",
                                                   "long_name": "measured angle of repose"}),
         "repose_angle_sigma": (("mu", "seed"), sigma, {"units": "degree",
                                                        "long_name": "fit standard error"}),
         "heap_apex": (("mu", "seed"), apex, {"units": "m", "long_name": "heap apex height"}),
         "status": (("mu", "seed"), status.astype(str), {"long_name": "run status"}),
         "repose_angle_mean": ("mu", np.nanmean(alpha, axis=1) if np.isfinite(alpha).any()
                               else np.full(len(mus), np.nan),
                               {"units": "degree", "long_name": "seed mean angle of repose"}),
         "arctan_mu": ("mu", np.degrees(theory.repose_angle(mus)),
                       {"units": "degree", "long_name": "arctan(mu_s), as the theory assumes"})},
        coords={"mu": ("mu", mus, {"units": "1", "long_name": "sliding friction mu_s"}),
                "seed": ("seed", seeds, {"units": "1", "long_name": "packing seed"})})
    return dataset_provenance(out, recs, cfg)


def summary(ds) -> list[str]:
    out = []
    for mu in ds["mu"].values:
        x = ds.sel(mu=mu)
        out.append(f"mu={mu:.3f}: repose angle {float(x.repose_angle_mean):.1f} deg "
                   f"(seeds {', '.join(f'{v:.1f}' for v in x.repose_angle.values)}), "
                   f"arctan mu = {float(x.arctan_mu):.1f} deg")
    return out


CAPTION_REPOSE_ANGLE = """\
Angle of repose of the heap the grains form without loops (pile scene; mold lifted at
{{ snakemake.config["scenes"]["pile"].get("protocol", {}).get("lift_speed", 0.2) }} m/s),
measured from the surface slope, against alpha = arctan(mu), which the theory assumes.
mu = {{ snakemake.config["scenes"]["pile"]["mu"] }} (mu_r = mu_s), seeds
{{ snakemake.config["scenes"]["pile"]["seeds"] }}.
"""

SCHEMA = block_schema(
    "no loops: the grains collapse into a heap; angle of repose vs mu", ["mu", "seeds"],
    {"mu": mu_list("sliding friction coefficients [1] (mu_r = mu_r_ratio mu)"),
     "seeds": seeds(),
     "more_seeds": {**MORE_SEEDS_REF, "description": "seeds for some mu lines only (the "
                    "lines the S_c comparison reads), fixed from a pilot's spread"},
     **overrides()})

KIND = Kind(
    name="pile", scene="pile", collect="repose", prefix="pile/", order=30,
    outputs=("repose.nc",),
    figures={"repose_angle": Figure({"data": "repose.nc"}, CAPTION_REPOSE_ANGLE)},
    schema=SCHEMA, dataset=repose, summary=summary, more_seeds=True,
    titles={"repose.nc": "elastogranular pile angles of repose per (mu, seed)"},
)

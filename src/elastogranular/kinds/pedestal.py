"""The column on a pedestal of its own diameter with S_i > S_c (the paper's Fig. 5b):
its loops' final spacings and their time series."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from .. import cf, record
from ..collect import dataset_provenance, record_rows
from . import Figure, Kind, block_schema, mu_list, numbers, overrides, seeds, spacings


def pedestal(paths: list[str | Path], cfg: dict | None = None) -> xr.Dataset:
    """Final loop spacings (mean, median) and loop-spacing time series per run."""
    recs = [record.read(p) for p in paths]
    rows = record_rows(recs)
    n = len(rows)
    mean = np.full(n, np.nan)
    med, Hr = mean.copy(), mean.copy()
    removed = np.zeros(n)
    series = []
    for k, ds in enumerate(recs):
        if ds.attrs["status"] != "ok":
            series.append(None)
            continue
        d = float(ds.attrs["param_d"])
        mean[k] = float(ds["spacing_mean"]) / d
        med[k] = float(ds["spacing_median"]) / d
        Hr[k] = float(ds["H_f_over_H_i"])
        removed[k] = float(ds["n_removed"]) if "n_removed" in ds else 0
        if "loop_com_z" in ds:
            z = np.sort(ds["loop_com_z"].values, axis=1)
            z = np.where(z >= 0, z, np.nan)
            s = np.diff(z, axis=1) / d
            series.append((ds["loop_time"].values, np.nanmean(s, axis=1),
                           np.nanmedian(s, axis=1)))
        else:
            series.append(None)
    nt = max((len(s[0]) for s in series if s is not None), default=0)
    ts = np.full((n, nt), np.nan)
    sm, sd = ts.copy(), ts.copy()
    for k, s in enumerate(series):
        if s is not None:
            m = len(s[0])
            ts[k, :m], sm[k, :m], sd[k, :m] = s
    out = xr.Dataset(
        {"mu": ("run", [float(r["mu"]) for r in rows], {"units": "1", "long_name": "mu_s"}),
         "B": ("run", [float(r["B"]) for r in rows], {"units": "J", "long_name": "loop B"}),
         "S_i": ("run", [float(r["S_i"]) for r in rows], {"units": "1",
                                                          "long_name": cf.S_I_LONG_NAME}),
         "seed": ("run", [int(r["seed"]) for r in rows], {"units": "1", "long_name": "seed"}),
         "status": ("run", [str(ds.attrs["status"]) for ds in recs], {"long_name": "status"}),
         "spacing_mean_over_d": ("run", mean, {"units": "1", "long_name":
                                               "final mean local loop spacing / d"}),
         "spacing_median_over_d": ("run", med, {"units": "1", "long_name":
                                                "final median local loop spacing / d"}),
         "H_f_over_H_i": ("run", Hr, {"units": "1", "long_name": "final / initial height"}),
         "n_removed": ("run", removed, {"units": "1", "long_name": "grains fallen off"}),
         "time": (("run", "sample"), ts, {"units": "s", "long_name": "simulated time"}),
         "series_mean_over_d": (("run", "sample"), sm, {
             "units": "1", "long_name": "mean spacing of adjacent loop centres / d"}),
         "series_median_over_d": (("run", "sample"), sd, {
             "units": "1", "long_name": "median spacing of adjacent loop centres / d"})},
        coords={"run": ("run", [r["run_id"] for r in rows])})
    return dataset_provenance(out, recs, cfg)


def summary(ds) -> list[str]:
    out = []
    for k in range(ds.sizes["run"]):
        x = ds.isel(run=k)
        out.append(f"{str(x.run.values)}: final spacing mean "
                   f"{float(x.spacing_mean_over_d):.3f} d, median "
                   f"{float(x.spacing_median_over_d):.3f} d, {int(x.n_removed)} grains fell "
                   f"off, H_f/H_i {float(x.H_f_over_H_i):.3f}")
    return out


CAPTION_PEDESTAL_SPACINGS = """\
Columns on a pedestal of their own diameter with S_i above S_c (the paper's Fig. 5b):
mean (solid) and median (dashed) spacing of adjacent loops, over the main study's fitted
S_c at the same mu and B, against time while grains escape and fall off. mu =
{{ snakemake.config["scenes"]["pedestal"]["mu"] }},
B = {{ snakemake.config["scenes"]["pedestal"]["B"] }} J,
S_i = {{ snakemake.config["scenes"]["pedestal"]["S_i"] }} d, seeds
{{ snakemake.config["scenes"]["pedestal"]["seeds"] }}.
"""

SCHEMA = block_schema(
    "the column on a pedestal of its diameter (S_i > S_c): loop spacings vs time",
    ["mu", "B", "S_i", "seeds"],
    {"mu": mu_list("sliding friction coefficients [1] (each must be in grid.mu)"),
     "B": numbers("loop bending coefficients [J] (each in grid.B)"), "S_i": spacings(),
     "seeds": seeds(), **overrides()})

KIND = Kind(
    name="pedestal", scene="pedestal", collect="pedestal", prefix="pedestal/", order=20,
    outputs=("pedestal.nc",),
    figures={"pedestal_spacings": Figure({"data": "pedestal.nc",
                                          "critical": "critical_spacing.nc"},
                                         CAPTION_PEDESTAL_SPACINGS)},
    schema=SCHEMA, dataset=pedestal, summary=summary, on_grid_lines=True,
    titles={"pedestal.nc": "elastogranular columns on a pedestal: final loop spacings"},
)

"""Tall columns on a pedestal of their own diameter with S_i > S_c (the paper's Fig. 5a-b):
the loops' final spacings at SECTORS azimuths, the column's height during the removal
(normalised by S_c N_S in the figures, findings_pedestal) and the loop-spacing series."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import xarray as xr

from .. import cf, measure, record
from ..collect import dataset_provenance, record_rows
from ..scene import BEAD
from . import Figure, Kind, block_schema, mu_list, numbers, overrides, seeds, spacings

SECTORS = 8  # azimuths at which each loop's final height is read (the paper: "multiple
#              points around the circumference")


def final_spacings(ds: xr.Dataset) -> np.ndarray:
    """A pedestal record's final local spacings S_f [m], (spacing, sector): the lowest
    loop's height above the pedestal, then between neighbouring loops still on the column,
    at SECTORS azimuths (measure.final_spacings)."""
    typ = ds["particle_type"].values.astype(int)
    bead = typ == BEAD
    z = measure.loop_sector_heights(ds["final_position"].values[bead],
                                    ds["particle_loop"].values[bead].astype(int), SECTORS)
    return measure.final_spacings(z, ground=0.0)


def _pad(rows: list[np.ndarray | None], shape: tuple[int, ...]) -> np.ndarray:
    out = np.full((len(rows), *shape), np.nan)
    for k, r in enumerate(rows):
        if r is not None:
            out[(k, *(slice(0, m) for m in r.shape))] = r
    return out


def pedestal(paths: list[str | Path], cfg: dict | None = None) -> xr.Dataset:
    """Per run: the final local spacings S_f (SECTORS azimuths, from the pedestal up), their
    mean and median, the loops' count N_S = loops + 1 (the paper's spacings, with the
    column's foot and top), the column top during the removal, and the loop-spacing time
    series."""
    recs = [record.read(p) for p in paths]
    rows = record_rows(recs)
    n = len(rows)
    mean = np.full(n, np.nan)
    med, Hr, smean, smed, n_on = (mean.copy() for _ in range(5))
    removed, n_loops = np.zeros(n), np.zeros(n)
    cpu = np.array([float(ds["cpu_seconds"]) if "cpu_seconds" in ds else np.nan for ds in recs])
    sim = np.array([float(ds["simulated_time"]) if "simulated_time" in ds else np.nan
                    for ds in recs])
    series, sf, tops = [], [], []
    for k, ds in enumerate(recs):
        if ds.attrs["status"] != "ok":
            series.append(None)
            sf.append(None)
            tops.append(None)
            continue
        d = float(ds.attrs["param_d"])
        mean[k] = float(ds["spacing_mean"]) / d
        med[k] = float(ds["spacing_median"]) / d
        Hr[k] = float(ds["H_f_over_H_i"])
        removed[k] = float(ds["n_removed"]) if "n_removed" in ds else 0
        n_loops[k] = float(ds["n_loops"])
        s = final_spacings(ds) / d
        sf.append(s)
        n_on[k] = len(s)
        ok = s[np.isfinite(s)]
        smean[k], smed[k] = (float(f(ok)) if len(ok) else np.nan for f in (np.mean,
                                                                             np.median))
        mold = ds["z_mold"].values / d if "z_mold" in ds else np.full(ds.sizes.get(
            "time", 0), np.nan)  # instant removal: no rim to track
        tops.append(np.vstack([ds["time"].values, ds["H_top"].values / d, mold])
                    if "H_top" in ds else None)
        if "loop_com_z" in ds:
            z = np.sort(ds["loop_com_z"].values, axis=1)
            z = np.where(z >= 0, z, np.nan)
            sp = np.diff(z, axis=1) / d
            with warnings.catch_warnings():  # samples with every loop fallen off: NaN
                warnings.simplefilter("ignore", RuntimeWarning)
                series.append(np.vstack([ds["loop_time"].values, np.nanmean(sp, axis=1),
                                         np.nanmedian(sp, axis=1)]))
        else:
            series.append(None)
    nt = max((s.shape[1] for s in series if s is not None), default=0)
    ser = _pad(series, (3, nt))
    nh = max((t.shape[1] for t in tops if t is not None), default=0)
    top = _pad(tops, (3, nh))
    ns = max((s.shape[0] for s in sf if s is not None), default=0)
    S_f = _pad(sf, (ns, SECTORS))
    one = {"units": "1"}
    out = xr.Dataset(
        {"mu": ("run", [float(r["mu"]) for r in rows], {"units": "1", "long_name": "mu_s"}),
         "B": ("run", [float(r["B"]) for r in rows], {"units": "J", "long_name": "loop B"}),
         "S_i": ("run", [float(r["S_i"]) for r in rows], {"units": "1",
                                                          "long_name": cf.S_I_LONG_NAME}),
         "seed": ("run", [int(r["seed"]) for r in rows], {"units": "1", "long_name": "seed"}),
         "H_i_over_d": ("run", [r["H_i"] / r["d"] for r in rows],
                        {**one, "long_name": "target fill height / d"}),
         "status": ("run", [str(ds.attrs["status"]) for ds in recs], {"long_name": "status"}),
         "n_loops": ("run", n_loops, {**one, "long_name": "loops around the column"}),
         "N_S": ("run", n_loops + 1, {**one, "long_name": "spacings: loops + 1 (with the "
                                             "column's foot and top, as the paper counts)"}),
         "n_spacings_final": ("run", n_on, {**one, "long_name": "final spacings: loops "
                                                   "still on the column (from the pedestal)"}),
         "S_f": (("run", "spacing", "sector"), S_f, {
             **one, "long_name": "final local spacing / d, from the pedestal up (the lowest "
                                 "loop's height above it, then between neighbours), at "
                                 f"{SECTORS} azimuths"}),
         "S_f_mean_over_d": ("run", smean, {**one, "long_name": "mean of S_f over spacings "
                                                                "and azimuths / d"}),
         "S_f_median_over_d": ("run", smed, {**one, "long_name": "median of S_f over "
                                                                 "spacings and azimuths / d"}),
         "spacing_mean_over_d": ("run", mean, {"units": "1", "long_name":
                                               "final mean local loop spacing / d"}),
         "spacing_median_over_d": ("run", med, {"units": "1", "long_name":
                                                "final median local loop spacing / d"}),
         "H_f_over_H_i": ("run", Hr, {"units": "1", "long_name": "final / initial height"}),
         "n_removed": ("run", removed, {"units": "1", "long_name": "grains fallen off"}),
         "cpu_seconds": ("run", cpu, {"units": "s", "long_name": "the run's CPU time"}),
         "simulated_time": ("run", sim, {"units": "s", "long_name": "simulated time"}),
         "height_time": (("run", "tick"), top[:, 0], {"units": "s",
                                                      "long_name": "simulated time"}),
         "H_top_over_d": (("run", "tick"), top[:, 1], {
             **one, "long_name": "column top on the footprint / d"}),
         "z_mold_over_d": (("run", "tick"), top[:, 2], {
             **one, "long_name": "the lifted mold's rim above the pedestal / d"}),
         "time": (("run", "sample"), ser[:, 0], {"units": "s", "long_name": "simulated time"}),
         "series_mean_over_d": (("run", "sample"), ser[:, 1], {
             "units": "1", "long_name": "mean spacing of adjacent loop centres / d"}),
         "series_median_over_d": (("run", "sample"), ser[:, 2], {
             "units": "1", "long_name": "median spacing of adjacent loop centres / d"})},
        coords={"run": ("run", [r["run_id"] for r in rows])})
    return dataset_provenance(out, recs, cfg)


def summary(ds) -> list[str]:
    out = []
    for k in range(ds.sizes["run"]):
        x = ds.isel(run=k)
        out.append(f"{str(x.run.values)}: {int(x.n_loops)} loops, final spacing S_f mean "
                   f"{float(x.S_f_mean_over_d):.3f} d, median {float(x.S_f_median_over_d):.3f}"
                   f" d over {int(x.n_spacings_final)} spacings x {SECTORS} azimuths, "
                   f"{int(x.n_removed)} grains fell off, H_f/H_i {float(x.H_f_over_H_i):.3f}")
    return out


_WHICH = """mu = {{ snakemake.config["scenes"]["pedestal"]["mu"] }},
B = {{ snakemake.config["scenes"]["pedestal"]["B"] }} J,
S_i = {{ snakemake.config["scenes"]["pedestal"]["S_i"] }} d, seeds
{{ snakemake.config["scenes"]["pedestal"]["seeds"] }}, scene overrides
{{ snakemake.config["scenes"]["pedestal"]["scene"] }}."""

CAPTION_PEDESTAL_SPACINGS = """\
Columns on a pedestal of their own diameter with S_i above S_c (the paper's Fig. 5):
mean (solid) and median (dashed) spacing of adjacent loop centres, over the main study's
transition S_c at the same mu and B, against time while grains escape and fall off.
""" + _WHICH

CAPTION_PEDESTAL_HEIGHT = """\
Columns on a pedestal (the paper's Fig. 5b, left): the column top on the footprint during
the mold removal, over S_c N_S (N_S = loops + 1, the spacings with the column's foot and
top; S_c by escape from the main study). 1 if every spacing closes to S_c; dotted where the
main study only bounds S_c (a lower bound).
""" + _WHICH

CAPTION_PEDESTAL_FINAL = """\
Columns on a pedestal (the paper's Fig. 5b, right): mean (circles) and median (diamonds)
final spacing S_f over S_c by escape, against the measured angle of repose (open: arctan
mu). S_f is read at 8 azimuths between neighbouring loops and from the pedestal to the
lowest loop; 90 % t-intervals over the seeds, widened by S_c's own interval.
""" + _WHICH

SCHEMA = block_schema(
    "tall columns on a pedestal of their diameter (S_i > S_c; the paper's Fig. 5a-b): "
    "final loop spacings at 8 azimuths and the height during the removal",
    ["mu", "B", "S_i", "seeds"],
    {"mu": mu_list("sliding friction coefficients [1] (each must be in grid.mu)"),
     "B": numbers("loop bending coefficients [J] (each in grid.B)"), "S_i": spacings(),
     "seeds": seeds(), **overrides()})

_FIG_IN = {"data": "pedestal.nc", "critical": "critical_spacing.nc"}
KIND = Kind(
    name="pedestal", scene="pedestal", collect="pedestal", prefix="pedestal/", order=20,
    outputs=("pedestal.nc",),
    figures={"pedestal_spacings": Figure(_FIG_IN, CAPTION_PEDESTAL_SPACINGS),
             "pedestal_height": Figure(_FIG_IN, CAPTION_PEDESTAL_HEIGHT),
             "pedestal_final_spacing": Figure(_FIG_IN, CAPTION_PEDESTAL_FINAL)},
    schema=SCHEMA, dataset=pedestal, summary=summary, on_grid_lines=True,
    titles={"pedestal.nc": "elastogranular columns on a pedestal: final loop spacings and "
                           "heights"},
)

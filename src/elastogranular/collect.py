"""Side-study datasets from run records: repose angles, the ring curve, pedestal spacings.

Each function takes record paths (and what the workflow knows of them) and returns an
xarray Dataset with units, long names and provenance; cli ``collect`` writes them.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import xarray as xr

from . import __version__, cf, provenance, record, ring_theory, study_kinds, theory
from .scene import BEAD


def record_rows(recs: list[xr.Dataset]) -> list[dict]:
    """Each record's run id and sweep values, from its own parameters."""
    out = []
    for ds in recs:
        p = record.params_of(ds)
        out.append({"run_id": str(ds.attrs.get("run_id", "")), "mu": float(p["mu"]),
                    "B": float(p["B"]), "S_i": float(p["S_i"]), "seed": int(p["seed"]),
                    **{k: float(p[k]) for k in GEOMETRY}})
    return out


GEOMETRY = study_kinds.GEOMETRY_KEYS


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


def ring(path: str | Path, cfg: dict | None = None) -> xr.Dataset:
    """The ring-compression curve, F l^2/EI vs Delta/l, with both beam theories."""
    ds = record.read(path)
    if ds.attrs["status"] != "ok":
        raise RuntimeError(f"ring_compression run failed: {ds.attrs['status']}")
    R, length, EI = float(ds["ring_radius"]), float(ds["circumference"]), float(ds["EI"])
    F, Delta = ds["F"].values, ds["Delta"].values
    f = F * length**2 / EI
    out = xr.Dataset(
        {"F": ("load", F, {"units": "N", "long_name": "applied point force"}),
         "Delta": ("load", Delta, {"units": "m", "long_name": "loaded-diameter shortening"}),
         "F_l2_over_EI": ("load", f, {"units": "1", "long_name": "load F l^2/EI"}),
         "Delta_over_l": ("load", Delta / length, {"units": "1", "long_name": "Delta / l"}),
         "elastica_Delta_over_l": ("load", ring_theory.elastica_curve(f), {
             "units": "1", "long_name": "Euler-Bernoulli elastica (large deflection)"}),
         "small_deflection_Delta_over_l": ("load", ring_theory.small_deflection(f), {
             "units": "1", "long_name": "Euler-Bernoulli small deflection"})},
        coords={"load": ("load", np.arange(len(F)))})
    out["relative_error"] = ("load", (out["Delta_over_l"] / out["elastica_Delta_over_l"] - 1)
                             .values, {"units": "1", "long_name": "simulation / elastica - 1"})
    out.attrs.update({"ring_radius": R, "ring_radius_units": "m", "circumference": length,
                      "circumference_units": "m", "EI": EI, "EI_units": "N m2",
                      "B": float(ds.attrs["param_B"]), "h": float(ds.attrs["param_h"]),
                      "bead_spacing_r0": float(ds.attrs["bead_rest_length"]),
                      "n_beads": int(ds["n_beads"]), "dt": float(ds["dt"]),
                      "max_abs_relative_error": float(np.abs(out["relative_error"]).max())})
    return dataset_provenance(out, [ds], cfg)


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


# The model's y~ ~ P L^3 / EI with the load per loop P ~ rho g H R S and L ~ R, at fixed B
# (EI = B h). The study holds S_i in units of d, so S grows with d: slope 1 in d (the
# paper's 0 is for a spacing fixed in metres).
MODEL_SLOPES = {"H_i": 1.0, "R_mold": 4.0, "d": 1.0, "h": -1.0}


def varied_variable(row: dict, base: dict) -> str:
    """Which geometry variable a loop_bending run moves from the study's base ('base' if
    none); more than one is an error (the study moves one at a time)."""
    moved = [k for k in GEOMETRY if k in base and not np.isclose(row[k], float(base[k]))]
    if len(moved) > 1:
        raise ValueError(f"run {row['run_id']} moves {moved} from the base: one at a time")
    return moved[0] if moved else "base"


def loop_bending(paths: list[str | Path], cfg: dict | None = None,
                 gamma: float = 0.8) -> xr.Dataset:
    """Loop bending amplitude y~ vs H, R, d, h (one varied at a time) and log-log slopes.

    Per run, from the final particles its record holds: y~ of each loop
    (measure.loop_bending) off the floor (loops whose mean height is above d/2; the lowest
    loop rests on the floor), its mean over those loops (y_tilde, the fitted quantity: less
    noisy than one loop's peak) and its maximum (y_tilde_max). Only standing columns
    (H_f/H_i >= gamma; dense loops settle to 0.89-0.98, a collapsed column ends near 0.5)
    enter the fits; each slope is fitted to the base runs and the runs varying that
    variable, normalised by the base value and the base runs' mean y~.
    """

    recs = [record.read(p) for p in paths]
    rows = record_rows(recs)
    base = (cfg or {}).get("block", {}).get("base", {})
    for r in rows:
        r["varied"] = varied_variable(r, base)
    yt, ym, yl, mode, lam, ratio, P, D = _bending_per_run(recs, rows)
    varied = np.array([str(r["varied"]) for r in rows])
    standing = ratio >= gamma
    out = xr.Dataset(
        {"varied": ("run", varied, {"long_name": "variable varied from the base ('base')"}),
         **{k: ("run", np.array([float(r[k]) for r in rows]), {"units": "m", "long_name": k})
            for k in MODEL_SLOPES},
         "seed": ("run", np.array([int(r["seed"]) for r in rows]), {"units": "1"}),
         "status": ("run", [str(ds.attrs["status"]) for ds in recs], {"long_name": "status"}),
         "H_f_over_H_i": ("run", ratio, {"units": "1", "long_name": "final / initial height"}),
         "standing": ("run", standing.astype(int), {"units": "1",
                                                    "long_name": f"H_f/H_i >= {gamma}"}),
         "y_tilde": ("run", yt, {"units": "m", "long_name":
                                 "mean over loops of each loop's largest out-of-plane deviation"}),
         "y_tilde_max": ("run", ym, {"units": "m", "long_name": "largest deviation of any loop"}),
         "y_local": ("run", yl, {"units": "m", "long_name": "as y_tilde, modes m <= 2 removed "
                                 "(bending shorter than half the ring)"}),
         "mode": ("run", mode, {"units": "1", "long_name": "median dominant Fourier mode (>= 2)"}),
         "wavelength": ("run", lam, {"units": "m", "long_name": "median bending wavelength"}),
         "profile_phi": (("run", "bead"), P, {"units": "rad",
                                              "long_name": "angle along the most bent loop"}),
         "profile_dev": (("run", "bead"), D, {"units": "m", "long_name":
                                              "out-of-plane deviation of the most bent loop"})},
        coords={"run": ("run", [r["run_id"] for r in rows])})
    out = _with_slopes(out, varied, standing)
    out.attrs["gamma_standing"] = gamma
    return dataset_provenance(out, recs, cfg)


def _bending_per_run(recs: list, rows: list[dict]) -> tuple:
    """Per run: y~ (mean over the loops off the floor), its maximum, y_local, the median
    mode and wavelength, H_f/H_i, and the most bent loop's profile (run x bead, NaN-padded)."""
    from . import measure

    n = len(rows)
    yt, ym, yl, mode, lam, ratio = (np.full(n, np.nan) for _ in range(6))
    prof_phi, prof_dev = [], []
    for k, ds in enumerate(recs):
        prof_phi.append(np.zeros(0))
        prof_dev.append(np.zeros(0))
        if ds.attrs["status"] != "ok":
            continue
        ratio[k] = float(ds["H_f_over_H_i"])
        b = ds["particle_type"].values == BEAD
        lb = measure.loop_bending(ds["final_position"].values[b],
                                  ds["particle_loop"].values[b])
        off = lb["z_mean"] > float(rows[k]["d"]) / 2
        if not off.any():
            continue
        yt[k] = float(lb["y_tilde"][off].mean())
        ym[k] = float(lb["y_tilde"][off].max())
        yl[k] = float(lb["y_local"][off].mean())
        mode[k] = float(np.median(lb["mode"][off]))
        lam[k] = float(np.median(lb["wavelength"][off]))
        j = int(np.flatnonzero(off)[np.argmax(lb["y_tilde"][off])])
        prof_phi[k], prof_dev[k] = lb["phi"][j], lb["dev"][j]
    nb = max((len(p) for p in prof_phi), default=0)
    P = np.full((n, nb), np.nan)
    D = P.copy()
    for k in range(n):
        P[k, :len(prof_phi[k])] = prof_phi[k]
        D[k, :len(prof_dev[k])] = prof_dev[k]
    return yt, ym, yl, mode, lam, ratio, P, D


def _with_slopes(out: xr.Dataset, varied: np.ndarray, standing: np.ndarray) -> xr.Dataset:
    """The log-log slope of y~ (its mean, maximum and local part) against each varied
    variable, over the standing base runs and the runs varying it."""
    from . import measure

    base = (varied == "base") & standing
    slopes, sig, slopes_m, sig_m, slopes_l, sig_l = [], [], [], [], [], []
    for var in MODEL_SLOPES:
        sel = ((varied == var) | (varied == "base")) & standing
        x0 = float(np.nanmean(out[var].values[varied == "base"]))
        res = []
        for q in ("y_tilde", "y_tilde_max", "y_local"):
            y0 = float(np.nanmean(out[q].values[base])) if base.any() else np.nan
            res.append(measure.loglog_slope(out[var].values[sel] / x0, out[q].values[sel] / y0))
        (s, e), (sm, em), (sl, el) = res
        slopes_l.append(sl)
        sig_l.append(el)
        slopes.append(s)
        sig.append(e)
        slopes_m.append(sm)
        sig_m.append(em)
    vdim = ("variable", list(MODEL_SLOPES))
    out = out.assign_coords(variable=vdim[1])
    out["slope"] = ("variable", slopes, {"units": "1", "long_name":
                                         "fitted d log(y~/y~0) / d log(X/X0)"})
    out["slope_sigma"] = ("variable", sig, {"units": "1", "long_name": "slope standard error"})
    out["slope_of_max"] = ("variable", slopes_m, {"units": "1",
                                                  "long_name": "slope of y_tilde_max"})
    out["slope_of_max_sigma"] = ("variable", sig_m, {"units": "1"})
    out["slope_of_local"] = ("variable", slopes_l, {"units": "1",
                                                    "long_name": "slope of y_local"})
    out["slope_of_local_sigma"] = ("variable", sig_l, {"units": "1"})
    out["model_slope"] = ("variable", list(MODEL_SLOPES.values()),
                          {"units": "1", "long_name": "the paper's model: y~ ~ H R^4 d^0 / h"})
    return out



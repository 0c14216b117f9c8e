"""Side-study datasets from run records: repose angles, the ring curve, pedestal spacings.

Each function takes record paths (and what the workflow knows of them) and returns an
xarray Dataset with units, long names and provenance; cli ``collect`` writes them.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import xarray as xr

from . import __version__, cf, provenance, record, ring_theory, study_kinds, theory
from .scene import BEAD


def _rows(recs: list[xr.Dataset]) -> list[dict]:
    """Each record's run id and sweep values, from its own parameters."""
    out = []
    for ds in recs:
        p = record.params_of(ds)
        out.append({"run_id": str(ds.attrs.get("run_id", "")), "mu": float(p["mu"]),
                    "B": float(p["B"]), "S_i": float(p["S_i"]), "seed": int(p["seed"]),
                    **{k: float(p[k]) for k in GEOMETRY}})
    return out


GEOMETRY = study_kinds.GEOMETRY_KEYS


def _provenance(ds: xr.Dataset, recs: list[xr.Dataset], cfg: dict | None) -> xr.Dataset:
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
    rows = _rows(recs)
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
    return _provenance(out, recs, cfg)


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
    return _provenance(out, [ds], cfg)


def pedestal(paths: list[str | Path], cfg: dict | None = None) -> xr.Dataset:
    """Final loop spacings (mean, median) and loop-spacing time series per run."""
    recs = [record.read(p) for p in paths]
    rows = _rows(recs)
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
    return _provenance(out, recs, cfg)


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
    from . import measure

    recs = [record.read(p) for p in paths]
    rows = _rows(recs)
    base = (cfg or {}).get("block", {}).get("base", {})
    for r in rows:
        r["varied"] = varied_variable(r, base)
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
    out.attrs["gamma_standing"] = gamma
    return _provenance(out, recs, cfg)


# The compression dataset's per-run scalars; their units and long names are the record's.
COMPRESSION_VARS = (
    "H_f_over_H_i", "H_c", "peak_stress", "peak_is_bound", "strain_at_peak", "final_strain",
    "grains_escaped", "max_loop_slip_over_d", "max_bond_tension", "max_bond_strain_load",
    "max_loop_tension_final", "inertial_number_peak", "inertial_number_weight",
    "plate_froude", "cpu_seconds", "wall_time", "dt",
)


def compression(paths: list[str | Path], cfg: dict | None = None) -> xr.Dataset:
    """Per run: the standing column, its peak (or bound), failure mode, loop tensions, and
    its stress-strain curve (run x sample, NaN past its end). Rigid rings have B = inf."""
    from .measure import FAILURE_MODES, failure_mode, peak_state

    recs = [record.read(p) for p in paths]
    rows = _rows(recs)
    n = len(rows)
    gamma = float(((cfg or {}).get("fit") or {}).get("gamma", 0.9))
    rigid = np.array([ds.attrs.get("scene") == "compression_rigid" for ds in recs])
    ok = np.array([ds.attrs.get("status") == "ok" for ds in recs])
    data = {}
    for k in COMPRESSION_VARS:
        units, long = record.SCALARS.get(k) or record.SCENE_SCALARS[k]
        v = np.full(n, np.nan)
        for i, ds in enumerate(recs):
            if ok[i] and k in ds:
                v[i] = float(ds[k])
        data[k] = ("run", v, {"units": units, "long_name": long.removeprefix("compression: ")})
    # the peak and the failure mode from each record's curve (analysis, not simulation:
    # a change to their criteria re-collects, it reruns nothing)
    mode = np.full(n, -1)
    for i, ds in enumerate(recs):
        if not (ok[i] and "plate_stress" in ds):
            continue
        e, sig = ds["plate_strain"].values, ds["plate_stress"].values
        k, held = peak_state(e, sig)
        data["peak_stress"][1][i], data["strain_at_peak"][1][i] = sig[k], e[k]
        data["peak_is_bound"][1][i] = int(held)
        mode[i] = FAILURE_MODES.index(failure_mode(
            held, float(ds["max_loop_slip_over_d"]), int(ds["grains_escaped"]),
            float(ds["plate_n_footprint"].values[0])))
    ns = max((ds.sizes.get("plate_time", 0) for ds in recs), default=0)
    stress, strain = np.full((n, ns), np.nan), np.full((n, ns), np.nan)
    for i, ds in enumerate(recs):
        if ok[i] and "plate_stress" in ds:
            m = ds.sizes["plate_time"]
            stress[i, :m] = ds["plate_stress"].values
            strain[i, :m] = ds["plate_strain"].values
    out = xr.Dataset(
        {"mu": ("run", [r["mu"] for r in rows], {"units": "1", "long_name": "mu_s"}),
         "B": ("run", np.where(rigid, np.inf, [r["B"] for r in rows]),
               {"units": "J", "long_name": "loop B (inf: rigid rings)"}),
         "S_i": ("run", [r["S_i"] for r in rows], {"units": "1", "long_name": cf.S_I_LONG_NAME}),
         "seed": ("run", [r["seed"] for r in rows], {"units": "1", "long_name": "seed"}),
         "rigid": ("run", rigid.astype(int), {"units": "1", "long_name": "1: rigid rings"}),
         "plate_speed": ("run", [float(record.params_of(ds)["plate_speed"]) for ds in recs],
                         {"units": "m s-1", "long_name": "plate speed"}),
         "status": ("run", [str(ds.attrs["status"]) for ds in recs], {"long_name": "status"}),
         "stood": ("run", (data["H_f_over_H_i"][1] >= gamma).astype(int), {
             "units": "1", "long_name": f"1: the column stood (H_f/H_i >= gamma = {gamma:g}) "
             "before the plate came; 0: it had fallen, and the plate pressed a heap"}),
         "failure_mode": ("run", mode, {
             "units": "1", "long_name": "what ended the column's load-bearing",
             "flag_values": np.arange(len(FAILURE_MODES)),
             "flag_meanings": " ".join(m.replace(" ", "_") for m in FAILURE_MODES)}),
         **data,
         "stress": (("run", "sample"), stress, {"units": "Pa", "long_name": "plate stress"}),
         "strain": (("run", "sample"), strain, {"units": "1", "long_name": "plate strain"})},
        coords={"run": [r["run_id"] for r in rows]})
    return _provenance(out, recs, cfg)


def compression_table(ds: xr.Dataset, critical: xr.Dataset) -> str:
    """The compression table of docs/compression.md (markdown): per run, by mu, spacing
    and loops, the column's H_f/H_i before the plate came ('collapsed' below gamma: the
    plate then pressed a partly fallen column), the peak plate stress ('>=' where only a
    bound), the strain there, the failure mode, grains escaped, the largest bond tension
    and the CPU time."""
    from .figures.compression_peak import spacing_over_s_c

    x = spacing_over_s_c(ds, critical)
    modes = str(ds["failure_mode"].attrs["flag_meanings"]).split()
    head = ("| μ | S_i/d | S_i/S_c | loops | seed | H_f/H_i before | peak stress [kPa] | "
            "strain at peak | failure | grains escaped | max bond tension [N] | CPU [s] |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    rows = []
    order = np.lexsort((ds["seed"].values, ds["rigid"].values, ds["S_i"].values,
                        ds["mu"].values))
    for k in order:
        r = ds.isel(run=int(k))
        loops = "rigid rings" if int(r["rigid"]) else f"strings (B = {float(r['B']):g} J)"
        if str(r["status"].values) != "ok":
            rows.append(f"| {float(r['mu']):g} | {float(r['S_i']):g} | {x[k]:.2f} | {loops} | "
                        f"{int(r['seed'])} | {str(r['status'].values)} | | | | | | |")
            continue
        stood = int(r["stood"])
        peak = float(r["peak_stress"]) / 1e3
        peak_s = (f"≥ {peak:.1f}" if float(r["peak_is_bound"]) == 1 else f"{peak:.1f}")
        tension = float(r["max_bond_tension"])
        rows.append(
            f"| {float(r['mu']):g} | {float(r['S_i']):g} | {x[k]:.2f} | {loops} | "
            f"{int(r['seed'])} | {float(r['H_f_over_H_i']):.3f}"
            f"{'' if stood else ' (collapsed)'} | {peak_s} | "
            f"{float(r['strain_at_peak']):.3f} | "
            f"{modes[int(r['failure_mode'])].replace('_', ' ')} | "
            f"{int(r['grains_escaped'])} | {'–' if not np.isfinite(tension) else f'{tension:.1f}'}"
            f" | {float(r['cpu_seconds']):.0f} |")
    return head + "\n".join(rows) + "\n" + _pairs_table(rigid_vs_strings(ds))


PAIR_EVEN = 0.1  # |log10 ratio| below which a pair counts as even (a factor 1.26)


def rigid_vs_strings(ds: xr.Dataset) -> list[dict]:
    """Rigid rings against strings on the same pour (mu, S_i, seed): the largest stress
    each column bore up to the strain both reached (a peak that is only a bound compares
    like with like only there), their ratio and the verdict (rigid / even / strings)."""
    strain, stress = ds["strain"].values, ds["stress"].values
    rigid = ds["rigid"].values.astype(bool)
    ok = ds["status"].values == "ok"
    key = list(zip(ds["mu"].values.round(6), ds["S_i"].values.round(6), ds["seed"].values,
                   strict=True))
    out = []
    for i in np.flatnonzero(rigid & ok):
        js = [j for j in np.flatnonzero(~rigid & ok) if key[j] == key[i]]
        if not js:
            continue
        j = js[0]
        e = min(np.nanmax(strain[i]), np.nanmax(strain[j]))
        s_r = float(np.nanmax(np.where(strain[i] <= e, stress[i], np.nan)))
        s_s = float(np.nanmax(np.where(strain[j] <= e, stress[j], np.nan)))
        lr = math.log10(max(s_r, 1e-9) / max(s_s, 1e-9))
        out.append({"mu": float(key[i][0]), "S_i": float(key[i][1]), "seed": int(key[i][2]),
                    "strain": float(e), "rigid": s_r, "strings": s_s, "ratio": 10**lr,
                    "stood": (int(ds["stood"].values[i]), int(ds["stood"].values[j])),
                    "verdict": ("even" if abs(lr) < PAIR_EVEN else
                                "rigid" if lr > 0 else "strings")})
    return out


def sign_test(wins: int, losses: int) -> float:
    """Two-sided binomial sign test: the chance of a split at least this uneven if either
    side were as likely to bear more (ties left out)."""
    n, k = wins + losses, max(wins, losses)
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, m) for m in range(k, n + 1)) / 2**n
    return min(1.0, 2 * tail)


def _pairs_table(pairs: list[dict]) -> str:
    if not pairs:
        return ""
    head = ("\n| μ | S_i/d | seed | strain compared | rigid rings [kPa] | strings [kPa] | "
            "rigid / strings | bears more |\n|---|---|---|---|---|---|---|---|\n")
    rows = []
    for q in sorted(pairs, key=lambda q: (q["mu"], q["S_i"], q["seed"])):
        fell = {(1, 1): "", (1, 0): " (strings had collapsed)",
                (0, 1): " (rings had collapsed)", (0, 0): " (both had collapsed)"}[q["stood"]]
        rows.append(f"| {q['mu']:g} | {q['S_i']:g} | {q['seed']} | {q['strain']:.3f} | "
                    f"{q['rigid'] / 1e3:.1f} | {q['strings'] / 1e3:.1f} | {q['ratio']:.2g} | "
                    f"{q['verdict']}{fell} |")
    n = {v: sum(q["verdict"] == v for q in pairs) for v in ("rigid", "even", "strings")}
    foot = (f"\nRigid rings bear more in {n['rigid']} of {len(pairs)} pairs, strings in "
            f"{n['strings']}, {n['even']} even (within a factor {10**PAIR_EVEN:.2f}); "
            f"two-sided sign test p = {sign_test(n['rigid'], n['strings']):.2g}.\n")
    return head + "\n".join(rows) + "\n" + foot

"""Loop bending against the column's geometry (the paper's Fig. 4a-e): y~ vs H, R, d, h,
one varied at a time, and the log-log slopes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from .. import record
from ..collect import GEOMETRY, dataset_provenance, record_rows
from ..scene import BEAD
from . import Figure, Kind, block_schema, number, overrides, seeds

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
    from .. import measure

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
    from .. import measure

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


def summary(ds) -> list[str]:
    out = []
    for v in ds["variable"].values:
        x = ds.sel(variable=v)
        out.append(f"{v}: slope {float(x.slope):.2f} +- {float(x.slope_sigma):.2f} (of the "
                   f"max: {float(x.slope_of_max):.2f} +- {float(x.slope_of_max_sigma):.2f}; "
                   f"without the saddle: {float(x.slope_of_local):.2f} +- "
                   f"{float(x.slope_of_local_sigma):.2f}), model {float(x.model_slope):g}")
    return out


def cases(block: dict) -> list[tuple[str, dict]]:
    """(varied, geometry): the base, then each of vary's variables moved alone."""
    out = [("base", dict(block["base"]))]
    for var, values in (block.get("vary") or {}).items():
        out += [(var, {**block["base"], var: v}) for v in values]
    return out


def plan(cfg: dict, name: str, block: dict) -> list[dict]:
    """Every case's geometry at every seed, at the block's one (mu, B, S_i)."""
    from .. import study

    rows = []
    for varied, geo in cases(block):
        b = study.side_blocks(cfg, block, {k: float(v) for k, v in geo.items()})
        for seed in block["seeds"]:
            sweep = {"mu": float(block["mu"]), "B": float(block["B"]),
                     "S_i": float(block["S_i"]), "seed": int(seed)}
            rows.append(study.planned_run(cfg, name, KIND.scene, sweep, b,
                                          f"{KIND.prefix}runs/{b['preset']}", varied=varied))
    return rows


CAPTION_LOOP_BENDING = """\
Loop bending amplitude y~ (mean over the loops off the floor of each loop's largest
out-of-plane deviation from its own mean plane) against column height H, radius R, grain
diameter d and loop thickness h, each varied alone from the base geometry
{{ snakemake.config["loop_bending"]["base"] }}
(values {{ snakemake.config["loop_bending"]["vary"] }}),
normalised by the base; dashed lines are the model's slopes 1, 4, 0 and -1 (the paper's
Fig. 4a-d). Right: the deviation along the most bent loop for the smallest and largest d/R
(Fig. 4e). mu = {{ snakemake.config["loop_bending"]["mu"] }},
B = {{ snakemake.config["loop_bending"]["B"] }} J,
S_i = {{ snakemake.config["loop_bending"]["S_i"] }} d,
seeds {{ snakemake.config["loop_bending"]["seeds"] }}; only standing columns are fitted.
"""

SCHEMA = block_schema(
    "loop bending amplitude vs H, R, d, h (one varied at a time from base)",
    ["mu", "B", "S_i", "seeds", "base", "vary"],
    {"mu": number("sliding friction [1]", 0, 2), "B": number("bending coefficient [J]"),
     "S_i": number("loop spacing [d]", exclusive=True), "seeds": seeds(),
     "base": {"type": "object", "additionalProperties": False,
              "properties": {k: number(None, hi=None, exclusive=True) for k in GEOMETRY},
              "required": list(GEOMETRY), "description": "base geometry [m]"},
     "vary": {"type": "object", "additionalProperties": False, "minProperties": 1,
              "description": "values each variable takes, the others at base [m]",
              "properties": {k: {"type": "array", "minItems": 0,
                                 "items": number(None, hi=None, exclusive=True)}
                             for k in GEOMETRY}},
     **overrides(),
     "scene": {"type": "object", "default": {}, "description": "physical overrides [SI]"},
     "numerics": {"type": "object", "default": {}, "description": "numerics overrides"}})


KIND = Kind(
    name="loop_bending", scene="column", collect="loop_bending", prefix="loop_bending/",
    block="top", order=70, outputs=("loop_bending.nc",),
    figures={"loop_bending": Figure({"data": "loop_bending.nc"}, CAPTION_LOOP_BENDING)},
    schema=SCHEMA, dataset=loop_bending, summary=summary, plan=plan,
    titles={"loop_bending.nc": "elastogranular loop bending against the column's geometry"},
)

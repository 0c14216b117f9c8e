"""Standing columns loaded by a plate (the paper's Fig. 1b): stress-strain, peak stress,
failure mode; rigid rings and a helix (the paper's Fig. 5c, "stable in compression") on the
same pours."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from .. import cf, record
from ..collect import dataset_provenance, record_rows
from . import Figure, Kind, block_schema, mu_list, numbers, overrides, seeds, spacings

# The compression dataset's per-run scalars; their units and long names are the record's.
COMPRESSION_VARS = (
    "H_f_over_H_i", "H_c", "peak_stress", "peak_is_bound", "strain_at_peak", "final_strain",
    "grains_escaped", "max_loop_slip_over_d", "max_bond_tension", "max_bond_strain_load",
    "max_loop_tension_final", "inertial_number_peak", "inertial_number_weight",
    "plate_froude", "cpu_seconds", "wall_time", "dt",
)


def _peaks(recs: list, ok: np.ndarray, data: dict) -> np.ndarray:
    """Each run's peak (into ``data``) and failure mode from its record's curve (analysis,
    not simulation: a change to their criteria re-collects, it reruns nothing)."""
    from ..measure import FAILURE_MODES, failure_mode, peak_state

    mode = np.full(len(recs), -1)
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
    return mode


def _curves(recs: list, ok: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Every run's stress-strain curve, run x sample, NaN past its end."""
    ns = max((ds.sizes.get("plate_time", 0) for ds in recs), default=0)
    stress, strain = np.full((len(recs), ns), np.nan), np.full((len(recs), ns), np.nan)
    for i, ds in enumerate(recs):
        if ok[i] and "plate_stress" in ds:
            m = ds.sizes["plate_time"]
            stress[i, :m] = ds["plate_stress"].values
            strain[i, :m] = ds["plate_strain"].values
    return stress, strain


# What holds a compressed column's grains in (the dataset's ``form``), by record scene.
FORMS = {"compression": "strings", "compression_rigid": "rigid_rings",
         "compression_helix": "helix"}


def forms(ds: xr.Dataset) -> np.ndarray:
    """Each run's form as a name (strings, rigid_rings, helix); a dataset collected before
    the helix had only ``rigid``."""
    if "form" in ds:
        names = str(ds["form"].attrs["flag_meanings"]).split()
        return np.array([names[int(f)] for f in ds["form"].values])
    return np.where(ds["rigid"].values.astype(bool), "rigid_rings", "strings")


def compression(paths: list[str | Path], cfg: dict | None = None) -> xr.Dataset:
    """Per run: the standing column, its peak (or bound), failure mode, loop tensions, and
    its stress-strain curve (run x sample, NaN past its end). Rigid rings have B = inf; a
    helix has its rod's B and its pitch as S_i."""
    from ..measure import FAILURE_MODES

    recs = [record.read(p) for p in paths]
    rows = record_rows(recs)
    n = len(rows)
    gamma = float(((cfg or {}).get("fit") or {}).get("gamma", 0.9))
    form = np.array([list(FORMS).index(ds.attrs.get("scene", "compression")) for ds in recs])
    rigid = form == list(FORMS).index("compression_rigid")
    ok = np.array([ds.attrs.get("status") == "ok" for ds in recs])
    data = {}
    for k in COMPRESSION_VARS:
        units, long = record.SCALARS.get(k) or record.SCENE_SCALARS[k]
        v = np.full(n, np.nan)
        for i, ds in enumerate(recs):
            if ok[i] and k in ds:
                v[i] = float(ds[k])
        data[k] = ("run", v, {"units": units, "long_name": long.removeprefix("compression: ")})
    mode = _peaks(recs, ok, data)
    stress, strain = _curves(recs, ok)
    out = xr.Dataset(
        {"mu": ("run", [r["mu"] for r in rows], {"units": "1", "long_name": "mu_s"}),
         "B": ("run", np.where(rigid, np.inf, [r["B"] for r in rows]),
               {"units": "J", "long_name": "loop B (inf: rigid rings)"}),
         "S_i": ("run", [r["S_i"] for r in rows], {"units": "1", "long_name": cf.S_I_LONG_NAME}),
         "seed": ("run", [r["seed"] for r in rows], {"units": "1", "long_name": "seed"}),
         "rigid": ("run", rigid.astype(int), {"units": "1", "long_name": "1: rigid rings"}),
         "form": ("run", form, {"units": "1", "long_name": "what holds the grains in",
                                "flag_values": np.arange(len(FORMS)),
                                "flag_meanings": " ".join(FORMS.values())}),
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
    return dataset_provenance(out, recs, cfg)


def summary(ds) -> list[str]:
    out = []
    form = forms(ds)
    for k in range(ds.sizes["run"]):
        x = ds.isel(run=k)
        kind = {"rigid_rings": "rigid rings", "helix": f"helix, B {float(x.B):g} J"}.get(
            form[k], f"B {float(x.B):g} J")
        mode = (str(x.failure_mode.attrs["flag_meanings"]).split()[int(x.failure_mode)]
                if int(x.failure_mode) >= 0 else "-")
        out.append(f"{str(x.run.values)} ({kind}): peak {float(x.peak_stress):.4g} Pa"
                   f"{' (bound)' if float(x.peak_is_bound) == 1 else ''} at strain "
                   f"{float(x.strain_at_peak):.3f}, {mode}, {str(x.status.values)}")
    return out


def plan(cfg: dict, name: str, block: dict) -> list[dict]:
    """The strings' runs, rigid rings at rigid_S_i, and a helix (helix: its pitches S_i, its
    rod's B, its own numerics over the block's, and optionally fewer mu and seeds) on the
    same (mu, seed): the same pours, so that each pairs with the strings."""
    from .. import config, params, study

    runs = study.side_runs(cfg, name, block)
    b = study.side_blocks(cfg, block)
    folder = f"{KIND.prefix}runs/{b['preset']}"
    if block.get("rigid_S_i"):
        rows = study.sweep_rows({**block, "S_i": block["rigid_S_i"]},
                                config.SCENE_KEYS["compression_rigid"])
        runs += [study.planned_run(cfg, name, "compression_rigid", r, b, folder) for r in rows]
    helix = block.get("helix")
    if helix:
        hb = {**b, "numerics": {**b["numerics"], **helix.get("numerics", {})}}
        only = {k: helix[k] for k in ("mu", "seeds") if k in helix}
        for k, v in only.items():
            if not set(v) <= set(block[k]):
                raise params.ParameterError(
                    f"scenes.{name}.helix.{k} = {v}: the helix pairs with the strings; "
                    f"allowed: values of scenes.{name}.{k} {block[k]}")
        rows = study.sweep_rows({**block, "S_i": helix["S_i"], "B": helix["B"], **only},
                                config.SCENE_KEYS["compression_helix"])
        runs += [study.planned_run(cfg, name, "compression_helix", r, hb, folder)
                 for r in rows]
    return runs


CAPTION_COMPRESSION_CURVES = """\
Standing columns loaded by a rigid plate moving down at a constant speed (a simulated
version of the paper's Fig. 1b load test): plate stress (force / pi R_mold^2) against
plate strain, one panel per mu, coloured by S_i / S_c (the main study's transition S_c),
strings solid, rigid rings dashed. mu = {{ snakemake.config["scenes"]["compression"]["mu"] }},
S_i = {{ snakemake.config["scenes"]["compression"]["S_i"] }} d (rigid rings at
{{ snakemake.config["scenes"]["compression"]["rigid_S_i"] }} d), seeds
{{ snakemake.config["scenes"]["compression"]["seeds"] }}.
"""

CAPTION_COMPRESSION_PEAK = """\
Peak plate stress of standing columns against S_i / S_c (the main study's transition S_c at
the same mu and B): filled markers are peaks the column passed, open markers with arrows
lower bounds (the run's stress or strain limit was reached first); circles strings,
squares rigid rings; dotted: the paper's "over 1e5 Pa". Simulations, not the paper's
experiment.
"""

SCHEMA = block_schema(
    "standing columns loaded by a plate (the paper's Fig. 1b): stress-strain, peak stress, "
    "failure mode; the figures normalise S_i by the main study's S_c",
    ["mu", "B", "S_i", "seeds"],
    {"mu": mu_list("sliding friction coefficients [1] (each in grid.mu, for S_c)"),
     "B": numbers("loop bending coefficients [J] (each in grid.B, for S_c)"),
     "S_i": spacings("initial loop spacings [d] (strings)"),
     "rigid_S_i": numbers("spacings [d] at which rigid rings are loaded too (same mu, seeds "
                          "and pours as the strings)", exclusive=True, nonempty=False),
     "helix": {"type": ["object", "null"], "additionalProperties": False,
               "required": ["S_i", "B"],
               "description": "a helix column (one open rod, as the helix study's) loaded "
               "too, on the same mu, seeds and pours; null for none",
               "properties": {
                   "mu": mu_list("its mu (default: the block's; each one of them)"),
                   "seeds": seeds(),
                   "S_i": numbers("its pitches [d]", exclusive=True),
                   "B": numbers("its rod's bending coefficients [J]", exclusive=True),
                   # no default: the workflow's validator fills defaults, and helix may be null
                   "numerics": {"type": "object",
                                "description": "numerics for the helix's runs only, over "
                                "the block's (keys of numerics:, e.g. "
                                "torsion_stiffness_scale)"}}},
     "seeds": seeds(),
     **overrides(numerics_note="; the strings need their true stretching stiffness "
                 "(bond_stiffness_scale, checked against stress_max before any run)")},
    nullable=True)

_WITH_S_C = {"data": "compression.nc", "critical": "critical_spacing.nc"}

KIND = Kind(
    name="compression", scene="compression", collect="compression", prefix="compression/",
    order=60, outputs=("compression.nc", "compression_table.md"),
    figures={"compression_curves": Figure(_WITH_S_C, CAPTION_COMPRESSION_CURVES),
             "compression_peak": Figure(_WITH_S_C, CAPTION_COMPRESSION_PEAK)},
    schema=SCHEMA, dataset=compression, summary=summary, plan=plan, on_grid_lines=True,
    fit_in_provenance=True,
    titles={"compression.nc": "elastogranular standing columns under a plate: stress-strain"},
)

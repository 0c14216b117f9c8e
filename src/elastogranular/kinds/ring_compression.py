"""One loop pinched by two opposite point forces (Appendix B), against both beam theories."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from .. import record, ring_theory
from ..collect import dataset_provenance
from . import Figure, Kind, block_schema, overrides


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


def summary(ds) -> list[str]:
    return [f"ring: max |Delta/l sim / elastica - 1| = "
            f"{100 * ds.attrs['max_abs_relative_error']:.2f} % over F l^2/EI "
            f"{float(ds.F_l2_over_EI.min()):.3g}..{float(ds.F_l2_over_EI.max()):.3g}"]


CAPTION_RING_COMPRESSION = """\
One loop pinched by two opposite point forces, no grains, no gravity (Appendix B): load
F l^2/EI against the shortening of the loaded diameter Delta/l (l the circumference), from
small to large deflection, against the Euler-Bernoulli elastica and its small-deflection
limit. B = {{ snakemake.config["scenes"]["ring_compression"]["B"] }} J, preset
{{ snakemake.config["preset"] }}, overrides
{{ snakemake.config["scenes"]["ring_compression"]["scene"] }}.
"""

SCHEMA = block_schema(
    "one loop pinched by two opposite point forces (Appendix B)", ["B"],
    {"B": {"type": "number", "exclusiveMinimum": 0, "maximum": 100,
           "description": "loop bending coefficient [J]"}, **overrides()})

KIND = Kind(
    name="ring_compression", scene="ring_compression", collect="ring",
    prefix="ring_compression/", order=40, outputs=("ring_compression.nc",),
    figures={"ring_compression": Figure({"data": "ring_compression.nc"},
                                        CAPTION_RING_COMPRESSION)},
    schema=SCHEMA, dataset=lambda paths, cfg: ring(paths[0], cfg), summary=summary,
    titles={"ring_compression.nc": "elastogranular one loop pinched by two point forces"},
)

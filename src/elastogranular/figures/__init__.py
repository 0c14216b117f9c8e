"""Figures: one module each, sharing style.py. Each reads netCDF and writes PNG + PDF."""

from __future__ import annotations

import importlib

FIGURES = ("heights_vs_spacings", "critical_vs_alpha", "sim_vs_theory", "ring_compression",
           "repose_angle", "pedestal_spacings", "rigid_vs_strings", "column_snapshots",
           "loop_bending", "lift_animation", "accuracy_cost", "s_c_map", "s_c_map_theory",
           "compression_curves", "compression_peak")


def render(name: str, out: str, style: dict, **inputs: str | None) -> None:
    """Render figure ``name`` from its input files (keywords the module's render takes)."""
    if name not in FIGURES:
        raise ValueError(f"unknown figure {name!r}; allowed: {FIGURES}")
    mod = importlib.import_module(f".{name}", __name__)
    mod.render(out=out, style=style, **{k: v for k, v in inputs.items() if v is not None})

"""Figures: one module each, sharing style.py. Each reads netCDF and writes PNG + PDF."""

from __future__ import annotations

import importlib

FIGURES = ("heights_vs_spacings", "critical_vs_alpha", "sim_vs_theory")


def render(name: str, heights: str | None, critical: str | None, out: str, style: dict) -> None:
    if name not in FIGURES:
        raise ValueError(f"unknown figure {name!r}; allowed: {FIGURES}")
    mod = importlib.import_module(f".{name}", __name__)
    mod.render(heights=heights, critical=critical, out=out, style=style)

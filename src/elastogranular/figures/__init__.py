"""Figures: one module each, sharing style.py. Each reads netCDF (or run records) and writes
PNG + PDF (an animation: GIF). Every module here but style is a figure; the study kinds
(kinds/) say which study draws it, from which files, with which caption."""

from __future__ import annotations

import importlib
import pkgutil

FIGURES = tuple(sorted(m.name for m in pkgutil.iter_modules(__path__)
                       if m.name not in ("style",) and not m.name.startswith("_")))


def render(name: str, out: str, style: dict, **inputs: str | None) -> None:
    """Render figure ``name`` from its input files (keywords the module's render takes)."""
    if name not in FIGURES:
        raise ValueError(f"unknown figure {name!r}; allowed: {FIGURES}")
    mod = importlib.import_module(f".{name}", __name__)
    mod.render(out=out, style=style, **{k: v for k, v in inputs.items() if v is not None})

"""Shared figure style: column width, fonts, colour map; options come from the config."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEFAULTS = {"width_in": 3.4, "height_in": 2.8, "dpi": 200, "font_size": 8, "cmap": "viridis"}


def setup(style: dict) -> dict:
    s = {**DEFAULTS, **(style or {})}
    plt.rcParams.update({"font.size": s["font_size"], "axes.labelsize": s["font_size"],
                         "legend.fontsize": s["font_size"] - 1, "figure.dpi": s["dpi"]})
    return s


def figure(s: dict, ncols: int = 1):
    return plt.subplots(1, ncols, figsize=(s["width_in"] * (1 if ncols == 1 else 1.0 * ncols / 1.4),
                                           s["height_in"]), constrained_layout=True)


def save(fig, out: str, s: dict) -> None:
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(f"{out}.png", dpi=s["dpi"])
    fig.savefig(f"{out}.pdf")
    plt.close(fig)

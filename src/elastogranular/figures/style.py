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


# the colour map's light end (viridis' yellow) is unreadable on white: lines and markers
# take the map's first 85 %
CMAP_TOP = 0.85


def colormap(s: dict):
    """The style's colour map, without its lightest end (see CMAP_TOP)."""
    import numpy as np
    from matplotlib.colors import ListedColormap

    base = plt.get_cmap(s["cmap"])
    return ListedColormap(base(np.linspace(0.0, CMAP_TOP, 256)), name=f"{base.name}_trunc")


def figure(s: dict, ncols: int = 1):
    return plt.subplots(1, ncols, figsize=(s["width_in"] * (1 if ncols == 1 else 1.0 * ncols / 1.4),
                                           s["height_in"]), constrained_layout=True)


def save(fig, out: str, s: dict) -> None:
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(f"{out}.png", dpi=s["dpi"])
    fig.savefig(f"{out}.pdf")
    plt.close(fig)


# The S_c estimates of critical_spacing.nc: value, interval ends, bound and its value.
ESTIMATES = {
    "height": ("S_c_mle_over_d", "S_c_mle_lo_over_d", "S_c_mle_hi_over_d", "S_c_mle_bound",
               "S_c_mle_bound_over_d", "by height at the line's γ"),
    "escape": ("S_c_escape_over_d", "S_c_escape_lo_over_d", "S_c_escape_hi_over_d",
               "S_c_escape_bound", "S_c_escape_bound_over_d", "by escape"),
    "transition": ("S_c_transition_over_d", "S_c_transition_lo_over_d",
                   "S_c_transition_hi_over_d", "S_c_transition_bound",
                   "S_c_transition_bound_over_d", "transition (seed brackets)"),
    "fit": ("S_c_over_d", "S_c_over_d_boot_lo", "S_c_over_d_boot_hi", "S_c_bound",
            "S_c_bound_over_d", "Appendix A (fit)"),
}


def estimate(c, which: str, sel: dict | None = None) -> dict:
    """One estimate's arrays from a critical_spacing dataset (optionally a selection)."""
    c = c.sel(sel) if sel else c
    v, lo, hi, bound, bval, label = ESTIMATES[which]
    return {"value": c[v].values, "lo": c[lo].values, "hi": c[hi].values,
            "bound": c[bound].values.astype(str), "bound_value": c[bval].values, "label": label}


def draw_estimate(ax, x, e: dict, *, color, marker="o", filled=True, label=None, ms=4):
    """Values with their interval; bounds as arrows from the bound ('<' down, '>' up)."""
    import numpy as np

    x = np.ravel(x)
    v, lo, hi = (np.ravel(e[k]) for k in ("value", "lo", "hi"))
    bound, bval = np.ravel(e["bound"]), np.ravel(e["bound_value"])
    ok = np.isfinite(v)
    # a bootstrap interval need not hold its point estimate: an end past it draws no bar
    err = np.vstack([np.where(np.isfinite(lo), v - lo, 0), np.where(np.isfinite(hi), hi - v, 0)])
    err = np.clip(np.nan_to_num(err), 0, None)
    mfc = color if filled else "white"
    if ok.any():
        ax.errorbar(x[ok], v[ok], yerr=err[:, ok], fmt=marker, ms=ms, color=color, mfc=mfc,
                    mec=color, capsize=1.5, lw=0.8, label=label)
        label = None
    for k in np.flatnonzero(~ok & np.isin(bound, ["<", ">"]) & np.isfinite(bval)):
        dy = -0.25 if bound[k] == "<" else 0.25
        ax.plot(x[k], bval[k], "_", ms=7, color=color, label=label)
        ax.annotate("", xy=(x[k], bval[k] + dy), xytext=(x[k], bval[k]),
                    arrowprops={"arrowstyle": "->", "color": color, "lw": 0.9})
        label = None

"""Accuracy vs cost: each variant's worst |H_f/H_i error| against the reference over its
cost relative to the reference (log x), with the Pareto front; one panel for the reduced
study, one for the full-size check if it was run. Only presets and front points are named."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.ticker import NullFormatter

from . import style as st

FLOOR = 1e-3  # an error of exactly 0 (the reference itself) is drawn at this floor


def _panel(ax, s, names, knob, cost_ratio, worst, front, title, spread=None):
    cost = 1 / cost_ratio
    err = np.maximum(worst, FLOOR)
    preset = knob == ""
    ax.scatter(cost[~preset], err[~preset], s=10, c="C0", label="one knob moved", zorder=3)
    ax.scatter(cost[preset], err[preset], s=28, marker="s", c="C3", label="presets", zorder=4)
    order = np.argsort(cost[front])
    ax.step(cost[front][order], err[front][order], where="post", color="k", lw=0.8,
            label="Pareto front", zorder=2)
    for c, e, name, f in zip(cost, err, names, front, strict=True):
        if f or "+" not in name:
            ax.annotate(name.split("+")[-1], (c, e), fontsize=s["font_size"] - 3,
                        xytext=(2, 2), textcoords="offset points")
    if spread is not None:
        ax.axhline(spread, color="0.5", ls=":", lw=0.8, label="largest seed spread")
    ax.axhline(0.02, color="C1", ls="--", lw=0.8, label="|error| = 0.02")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("cost / reference cost (core-seconds)")
    ax.set_title(title, fontsize=s["font_size"])


def render(out, style, data):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    full = "full_error" in ds and np.isfinite(ds["full_error"].values).any()
    fig, axes = st.figure(s, ncols=2 if full else 1)
    axes = np.atleast_1d(axes)
    names, knob = ds["variant"].values, ds["knob"].values
    spread = float(np.nanmax(ds["seed_spread"])) if "seed_spread" in ds else None
    _panel(axes[0], s, names, knob, ds["cost_ratio"].values, ds["worst_abs_error"].values,
           ds["pareto"].values == 1, f"reduced geometry, {ds.sizes['case']} cases", spread)
    axes[0].set_ylabel(r"worst $|\Delta H_f/H_i|$ against the reference")
    if full:
        ok = np.isfinite(ds["full_cost_ratio"].values)
        ferr = np.nanmax(np.abs(ds["full_error"].values), axis=1)
        _panel(axes[1], s, names[ok], knob[ok], ds["full_cost_ratio"].values[ok], ferr[ok],
               ds["full_pareto"].values[ok] == 1, f"full size, {ds.sizes['full_case']} case")
        axes[1].sharey(axes[0])
    axes[0].legend(loc="center left", frameon=False, fontsize=s["font_size"] - 2)
    st.save(fig, out, s)

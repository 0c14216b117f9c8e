"""Accuracy vs cost: each variant's worst |H_f/H_i error| against the reference, over its
cost relative to the reference (log x), with the Pareto front; full-size points if run."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.ticker import NullFormatter

from . import style as st

FLOOR = 1e-4  # errors of exactly 0 (the reference itself) are drawn at this floor


def render(out, style, data):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    fig, ax = st.figure(s)
    cost = 1 / ds["cost_ratio"].values  # fraction of the reference's core-seconds
    err = np.maximum(ds["worst_abs_error"].values, FLOOR)
    knob = ds["knob"].values
    front = ds["pareto"].values.astype(bool)
    ax.scatter(cost[knob != ""], err[knob != ""], s=10, c="C0", label="one knob moved",
               zorder=3)
    ax.scatter(cost[knob == ""], err[knob == ""], s=30, marker="s", c="C3", label="presets",
               zorder=4)
    order = np.argsort(cost[front])
    ax.step(cost[front][order], err[front][order], where="post", color="k", lw=0.8,
            label="Pareto front", zorder=2)
    for c, e, name in zip(cost, err, ds["variant"].values, strict=True):
        ax.annotate(name.split("+")[-1], (c, e), fontsize=s["font_size"] - 3,
                    xytext=(2, 2), textcoords="offset points")
    if "full_error" in ds:
        fcost = 1 / ds["full_cost_ratio"].values
        ferr = np.maximum(np.nanmax(np.abs(ds["full_error"].values), axis=1), FLOOR)
        ax.scatter(fcost, ferr, s=12, facecolors="none", edgecolors="C2",
                   label="full size, one case", zorder=3)
    if "seed_spread" in ds:
        ax.axhline(float(np.nanmax(ds["seed_spread"])), color="0.5", ls=":", lw=0.8,
                   label="largest seed spread")
    ax.axhline(0.02, color="C1", ls="--", lw=0.8, label="|error| = 0.02")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("cost / reference cost (core-seconds)")
    ax.set_ylabel(r"worst $|\Delta H_f/H_i|$ over the cases")
    ax.legend(loc="lower left", frameon=False, fontsize=s["font_size"] - 2)
    st.save(fig, out, s)

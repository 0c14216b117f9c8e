"""What S_c's accuracy costs: per line, each variant's S_c error at 90 % against the
core-hours of an S_c from n seeds (n = 2 ... 64, log x). The error is drawn apart: the
bias (upper end of |total S_c error|, horizontal dashes: it does not shrink with seeds)
and the sampling error 1.645 sd/sqrt(n) (dotted); their sum is the solid curve. Variants
whose bias is unknown (a bound, or not yet run) are left out."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.lines import Line2D

from . import style as st

N = np.unique(np.geomspace(2, 64, 12).astype(int))
SHOWN = ("base", "reference", "protocol_reference", "numerics")


def render(out, style, data):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    lines = list(ds["line"].values)
    fig, axes = st.figure(s, ncols=len(lines))
    axes = np.atleast_1d(axes)
    for ax, ln in zip(axes, lines, strict=True):
        k = 0
        for v in ds["variant"].values:
            y = ds.sel(variant=v, line=ln)
            if str(y["part"].values) not in SHOWN:
                continue
            bias = max(abs(float(y["bias_lo_over_d"])), abs(float(y["bias_hi_over_d"])))
            sd, c = float(y["seed_sd_over_d"]), float(y["core_seconds_per_chain"])
            if not (np.isfinite(bias) and np.isfinite(sd) and np.isfinite(c)):
                continue
            hours = N * c / 3600
            samp = 1.645 * sd / np.sqrt(N)
            col = f"C{k % 10}"
            k += 1
            ax.plot(hours, bias + samp, color=col, lw=1.2, label=v)
            ax.plot(hours, np.full_like(hours, bias), color=col, ls="--", lw=0.7)
            ax.plot(hours, samp, color=col, ls=":", lw=0.7)
        for t in ds["target"].values:
            ax.axhline(t, color="0.6", lw=0.5)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("core-hours per S_c (n seeds)")
        ax.set_title(f"μ = {float(ds.sel(line=ln)['mu']):g}", fontsize=s["font_size"])
    axes[0].set_ylabel("|S_c error| / d at 90 %")
    drawn = [ax for ax in axes if ax.get_legend_handles_labels()[0]]
    if drawn:  # the variants' colours, then what each line style draws
        h, lab = drawn[0].get_legend_handles_labels()
        key = [Line2D([], [], color="k", lw=1.2), Line2D([], [], color="k", ls="--", lw=0.7),
               Line2D([], [], color="k", ls=":", lw=0.7)]
        drawn[0].legend(h + key, lab + ["sum", "bias", "sampling"], loc="best",
                        frameon=False, fontsize=s["font_size"] - 3)
    for ax in set(axes) - set(drawn):  # a line with no variant's bias known (yet)
        ax.text(0.5, 0.5, "no bias known", transform=ax.transAxes, ha="center",
                fontsize=s["font_size"] - 2)
    st.save(fig, out, s)

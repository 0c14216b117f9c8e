"""Columns on a pedestal with S_i > S_c: loop spacing / S_c vs time (the paper's Fig. 5b).

S_c is the main study's transition estimate (critical_spacing.nc) at the same mu and B
(the Appendix-A fit where the transition is only a bound); lines are the mean (solid)
and median (dashed) spacing of adjacent loops.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import style as st


def render(out, style, data, critical):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    c = xr.load_dataset(critical)
    fig, ax = st.figure(s)
    mus = np.unique(ds["mu"].values)
    for k, run in enumerate(ds["run"].values):
        mu, B = float(ds["mu"][k]), float(ds["B"][k])
        cc = c.sel(mu=mu, B=B, method="nearest")
        S_c = float(cc["S_c_transition_over_d"])
        S_c = S_c if np.isfinite(S_c) else float(cc["S_c_over_d"])
        col = f"C{int(np.searchsorted(mus, mu))}"
        t = ds["time"].values[k]
        lab = f"$\\mu$={mu:g} ($S_c$={S_c:.2f}d)" if run == ds["run"].values[
            ds["mu"].values == mu][0] else None
        ax.plot(t, ds["series_mean_over_d"].values[k] / S_c, "-", color=col, lw=0.9, label=lab)
        ax.plot(t, ds["series_median_over_d"].values[k] / S_c, "--", color=col, lw=0.8)
    ax.axhline(1.0, color="k", lw=0.6, ls=":")
    ax.set_xlabel("simulated time [s] (mean solid, median dashed)")
    ax.set_ylabel(r"loop spacing $S/S_c$")
    ax.legend(loc="upper right", frameon=False)
    st.save(fig, out, s)

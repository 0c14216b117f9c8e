"""Measured angle of repose of heaps (pile scene) vs mu_s, against alpha = arctan(mu)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import style as st


def render(out, style, data):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    fig, ax = st.figure(s)
    mu = ds["mu"].values
    for j in range(ds.sizes["seed"]):
        ax.plot(mu, ds["repose_angle"].values[:, j], "o", ms=3, mfc="white", mec="C0",
                label="heaps (each seed)" if j == 0 else None)
    ax.plot(mu, ds["repose_angle_mean"], "s-", ms=4, color="C0", lw=0.8, label="seed mean")
    m = np.linspace(0, mu.max() * 1.05, 50)
    ax.plot(m, np.degrees(np.arctan(m)), "k--", lw=0.8, label=r"$\alpha=\arctan\mu$ (theory)")
    ax.set_xlabel(r"sliding friction $\mu_s$ ($\mu_r=\mu_s$)")
    ax.set_ylabel(r"angle of repose $\alpha$ [deg]")
    ax.set_xlim(0, None)
    ax.set_ylim(0, None)
    ax.legend(loc="upper left", frameon=False)
    st.save(fig, out, s)

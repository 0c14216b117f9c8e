"""Loop bending y~/y~0 vs H, R, d, h (log-log, model slopes as guides) and the bending
profile along the ring for the smallest and largest d/R (the paper's Fig. 4a-e)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from . import style as st

LABEL = {"H_i": "H/H_0", "R_mold": "R/R_0", "d": "d/d_0", "h": "h/h_0"}


def render(out, style, data):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    fig, axes = plt.subplots(1, 5, figsize=(s["width_in"] * 2.6, s["height_in"] * 0.9),
                             constrained_layout=True)
    varied = ds["varied"].values
    ok = ds["standing"].values.astype(bool)
    base = (varied == "base") & ok
    y0 = float(np.nanmean(ds["y_tilde"].values[base]))
    for ax, var in zip(axes[:4], ds["variable"].values, strict=True):
        var = str(var)
        sel = ((varied == var) | (varied == "base"))
        x0 = float(np.nanmean(ds[var].values[varied == "base"]))
        x = ds[var].values[sel] / x0
        y = ds["y_tilde"].values[sel] / y0
        st_ok = ok[sel]
        ax.loglog(x[st_ok], y[st_ok], "o", ms=3.5, color="C0", label="standing")
        if (~st_ok).any():
            ax.loglog(x[~st_ok], y[~st_ok], "x", ms=3.5, color="C3", label="collapsed")
        g = np.geomspace(0.4, 2.5, 20)
        m = float(ds["model_slope"].sel(variable=var))
        ax.loglog(g, g**m, "k--", lw=0.8, label=f"model slope {m:g}")
        sl, se = float(ds["slope"].sel(variable=var)), float(ds["slope_sigma"].sel(variable=var))
        ax.set_title(f"fit {sl:.2f} ± {se:.2f}", fontsize=s["font_size"])
        ax.set_xlabel(f"${LABEL[var]}$")
        ax.set_xlim(0.4, 2.5)
        ax.set_ylim(0.1, 10)
        ax.set_xticks([0.5, 1, 2], ["0.5", "1", "2"])
        ax.minorticks_off()
    axes[0].set_ylabel(r"$\tilde y/\tilde y_0$")
    axes[0].legend(loc="upper left", frameon=False, fontsize=s["font_size"] - 2)
    ax = axes[4]
    dr = ds["d"].values / ds["R_mold"].values
    cand = np.flatnonzero(ok & np.isfinite(ds["y_tilde"].values))
    if len(cand):
        for k, col in ((cand[np.argmin(dr[cand])], "C0"), (cand[np.argmax(dr[cand])], "C1")):
            d = float(ds["d"][k])
            ax.plot(ds["profile_phi"].values[k], ds["profile_dev"].values[k] / d, "-", lw=0.8,
                    color=col, label=f"d/R = {dr[k]:.2f}, $\\lambda$ = "
                    f"{float(ds['wavelength'][k]) / d:.1f} d")
    ax.set_xlabel(r"$\varphi$ along the ring [rad]")
    ax.set_ylabel(r"deviation from the loop plane / d")
    ax.legend(loc="upper right", frameon=False, fontsize=s["font_size"] - 2)
    st.save(fig, out, s)

"""Simulated S_c/d vs theory S_c/d, y = x line, filled by controlling branch (Fig. 4f)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import style as st


def render(out, style, heights=None, critical=None):
    s = st.setup(style)
    c = xr.load_dataset(critical)
    fig, ax = st.figure(s)
    x = c["theory_S_c_over_d"].values.ravel()
    y = c["S_c_over_d"].values.ravel()
    e = c["S_c_over_d_sigma"].values.ravel()
    br = c["theory_branch"].values.ravel()
    beta = np.broadcast_to(c["beta_he"].values, c["S_c_over_d"].shape).ravel()
    for name, filled in (("friction", True), ("bending", False)):
        m = br == name
        if m.any():
            ax.errorbar(x[m], y[m], yerr=e[m], fmt="o", ms=4, mfc="C0" if filled else "white",
                        mec="C0", color="C0", capsize=1.5, lw=0.8, label=f"{name} controlled")
    finite = np.isfinite(np.concatenate([x, y]))
    top = 1.15 * np.nanmax(np.concatenate([x, y])[finite]) if finite.any() else 2.0
    ax.plot([0, top], [0, top], "k--", lw=0.8, label="$y=x$")
    ax.set_xlim(0, top)
    ax.set_ylim(0, top)
    ax.set_xlabel(r"theory $S_c/d=\max(3\sin\alpha, (2\sin\alpha+1)/(1+2\beta_{he}))$")
    ax.set_ylabel("simulated $S_c/d$")
    ax.text(0.98, 0.03, f"$1/\\beta_{{he}}$ = {', '.join(f'{1 / b:.2g}' for b in np.unique(beta))}",
            transform=ax.transAxes, ha="right", va="bottom", fontsize=s["font_size"] - 1)
    ax.legend(loc="upper left", frameon=False)
    st.save(fig, out, s)

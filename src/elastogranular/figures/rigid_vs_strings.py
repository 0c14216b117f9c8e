"""S_c/d vs alpha for flexible strings and rigid rings (the paper's Fig. 2c squares)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import style as st


def render(out, style, critical, rigid):
    s = st.setup(style)
    fig, ax = st.figure(s)
    for path, lab, mk in ((critical, "strings", "o"), (rigid, "rigid rings", "s")):
        c = xr.load_dataset(path)
        a = np.degrees(np.arctan(c["mu"].values))
        for j, B in enumerate(c["B"].values):
            y = c["S_c_over_d"].values[:, j]
            e = c["S_c_over_d_sigma"].values[:, j]
            name = lab if np.isinf(B) else f"{lab}, B = {B:g} J"
            ax.errorbar(a, y, yerr=e, fmt=mk, ms=4, capsize=1.5, lw=0.8, label=name)
            th = c["theory_S_c_over_d"].values[:, j]
            ax.plot(a, th, ls="--", lw=0.7, color=ax.lines[-1].get_color())
    ax.set_xlabel(r"$\alpha=\arctan\mu$ [deg]")
    ax.set_ylabel(r"$S_c/d$ (theory dashed)")
    ax.set_ylim(0, None)
    ax.legend(loc="upper left", frameon=False)
    st.save(fig, out, s)

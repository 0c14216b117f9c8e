"""S_c/d vs alpha for flexible strings and rigid rings (the paper's Fig. 2c squares).

The transition estimate with its seed-bootstrap interval; bounds as arrows."""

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
            name = lab if np.isinf(B) else f"{lab}, B = {B:g} J"
            col = ("C0" if mk == "o" else "C3") if j == 0 else f"C{(j + 4) % 10}"
            st.draw_estimate(ax, a, st.estimate(c.isel(B=j), "transition"), color=col,
                             marker=mk, label=name + " (transition)")
            th = c["theory_S_c_over_d"].values[:, j]
            ax.plot(a, th, ls="--", lw=0.7, color=col)
    ax.set_xlabel(r"$\alpha=\arctan\mu$ [deg]")
    ax.set_ylabel(r"$S_c/d$ (theory dashed)")
    ax.set_ylim(0, None)
    ax.legend(loc="upper left", frameon=False)
    st.save(fig, out, s)

"""The helix's critical pitch against the loops' critical spacing (the paper's Fig. 5c,
claim (i): a helix column stands while its pitch is below the strings' S_c).

S_c of each, by escape (the grains kept on the footprint) and by height at each line's
gamma, with their 90 % profile intervals (bounds as arrows), against arctan mu; the
helix's at its pitch P in place of S_i, with each helix seed's bracket by escape (the
pitch it stood at to the one it fell at) as a bar beside it."""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import style as st


def render(out, style, critical, helix):
    s = st.setup(style)
    fig, ax = st.figure(s)
    for path, lab, mk, dx in ((critical, "loops", "o", -0.4), (helix, "helix", "D", 0.4)):
        c = xr.load_dataset(path)
        a = np.degrees(np.arctan(c["mu"].values))
        for j, B in enumerate(c["B"].values):
            for which, filled in (("escape", True), ("height", False)):
                st.draw_estimate(ax, a + dx, st.estimate(c.isel(B=j), which),
                                 color="C0" if mk == "o" else "C3", marker=mk, filled=filled,
                                 label=f"{lab}, B = {B:g} J ({st.ESTIMATES[which][-1]})")
    # the helix seeds' brackets by escape (stood at the low end, fell at the high end)
    h = xr.load_dataset(helix)
    a = np.degrees(np.arctan(h["mu"].values))
    lo, hi = (h[f"S_c_escape_seed_{e}_over_d"].values for e in ("lo", "hi"))
    for i in range(len(a)):
        for j in range(lo.shape[1]):
            for k in range(lo.shape[2]):
                if np.isfinite(lo[i, j, k]) and np.isfinite(hi[i, j, k]):
                    x = a[i] + 1.0 + 0.3 * k
                    ax.plot([x, x], [lo[i, j, k], hi[i, j, k]], color="C3", lw=2.5,
                            alpha=0.4, solid_capstyle="butt",
                            label="helix seeds' brackets" if i == j == k == 0 else None)
    ax.set_xlabel(r"$\alpha=\arctan\mu$ [deg]")
    ax.set_ylabel(r"$S_c/d$ (loops), critical pitch $P_c/d$ (helix)")
    ax.set_ylim(0, None)
    ax.legend(loc="upper left", frameon=False, fontsize="x-small")
    st.save(fig, out, s)

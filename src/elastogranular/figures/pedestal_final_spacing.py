"""Tall columns on a pedestal: the loops' final spacings S_f over S_c against the angle of
repose (the paper's Fig. 5b, right): their mean (circles) and median (diamonds) over the
spacings and azimuths of each seed, then over the seeds (t-interval), divided by the main
study's S_c by escape with its interval (findings_pedestal). alpha is the main study's
measured angle of repose where it has one, else arctan mu (open markers); spacings S_i
sit side by side. A line where S_c is only bounded gives a bound (an arrow).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from .. import findings_pedestal as fp
from . import style as st


def render(out, style, data, critical):
    s = st.setup(style)
    rows = fp.lines(xr.load_dataset(data), xr.load_dataset(critical))
    fig, ax = st.figure(s)
    spacings = sorted({r["S_i"] for r in rows})
    labelled = set()
    for r in rows:
        measured = np.isfinite(r["alpha_measured"])
        a = r["alpha_measured"] if measured else r["alpha_arctan_mu"]
        x = a + 0.6 * (spacings.index(r["S_i"]) - (len(spacings) - 1) / 2)
        for what, color, marker in (("mean", "C0", "o"), ("median", "C3", "D")):
            e = {k: np.array([r[f"{what}_over_S_c_escape"].get(k, np.nan)])
                 for k in ("value", "lo", "hi", "bound_value")}
            e["bound"] = np.array([r[f"{what}_over_S_c_escape"]["bound"]])
            lab = what if what not in labelled else None
            labelled.add(what)
            st.draw_estimate(ax, [x], e, color=color, marker=marker, filled=measured,
                             label=lab, ms=3.5)
    ax.axhline(1.0, color="k", lw=0.6, ls=":")
    ax.set_xlabel(r"angle of repose $\alpha$ [deg] (open: arctan $\mu$)")
    ax.set_ylabel(r"$S_f / S_c$ (by escape)")
    ax.legend(loc="best", frameon=False)
    st.save(fig, out, s)

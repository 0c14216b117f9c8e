"""Peak plate stress of standing columns against S_i / S_c (a simulated Fig. 1b load test).

S_c is the main study's transition estimate (critical_spacing.nc) at the run's mu and the
strings' B (rigid rings are placed by the strings' S_c at their mu). Filled markers are
peaks the column passed; open markers with an arrow are lower bounds (the run ended at
its stress or strain limit with the column still bearing). Strings are circles, rigid
rings squares, a helix (its pitch as S_i) triangles; the dotted line is the paper's "over
1e5 Pa". Columns that had fallen before the plate came (``stood`` 0) are counted in the
legend, not drawn.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..kinds.compression import forms
from . import style as st

MARKERS = {"strings": "o", "rigid_rings": "s", "helix": "^"}


def spacing_over_s_c(ds: xr.Dataset, c: xr.Dataset) -> np.ndarray:
    """S_i / S_c per run: the transition S_c at the run's mu and the strings' B (exact
    matches only: NaN where the main study has no such line, or only a bound)."""
    out = np.full(ds.sizes["run"], np.nan)
    strings = forms(ds) == "strings"
    for k in range(ds.sizes["run"]):
        mu = float(ds["mu"][k])
        B = ds["B"].values[(ds["mu"].values == mu) & strings]
        if not len(B) or mu not in c["mu"].values or float(B[0]) not in c["B"].values:
            continue
        S_c = float(c["S_c_transition_over_d"].sel(mu=mu, B=float(B[0])))
        out[k] = float(ds["S_i"][k]) / S_c
    return out


def render(out, style, data, critical):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    c = xr.load_dataset(critical)
    x = spacing_over_s_c(ds, c)
    fig, ax = st.figure(s)
    mus = np.unique(ds["mu"].values)
    form = forms(ds)
    fell = 0
    for k in range(ds.sizes["run"]):
        y = float(ds["peak_stress"][k])
        if not (np.isfinite(x[k]) and np.isfinite(y)):
            continue
        if not int(ds["stood"][k]):  # it fell before the plate came: no column to load
            fell += 1
            continue
        mu = float(ds["mu"][k])
        col = f"C{int(np.searchsorted(mus, mu))}"
        marker = MARKERS[form[k]]
        bound = float(ds["peak_is_bound"][k]) == 1
        ax.plot(x[k], y, marker, color=col, mfc="none" if bound else col, ms=5)
        if bound:
            ax.annotate("", (x[k], y * 1.6), (x[k], y),
                        arrowprops={"arrowstyle": "->", "color": col, "lw": 0.8})
    for k, mu in enumerate(mus):
        ax.plot([], [], "o", color=f"C{k}", label=f"$\\mu$={mu:g}")
    for f in ("rigid_rings", "helix"):
        if (form == f).any():
            ax.plot([], [], MARKERS[f], color="0.4", mfc="none", label=f.replace("_", " "))
    if fell:
        ax.plot([], [], " ", label=f"{fell} collapsed before loading (not drawn)")
    ax.axhline(1e5, color="k", lw=0.6, ls=":")
    ax.set_yscale("log")
    ax.set_xlabel(r"$S_i/S_c$ (open: lower bound)")
    ax.set_ylabel("peak plate stress [Pa]")
    ax.legend(loc="lower left", frameon=False)
    st.save(fig, out, s)

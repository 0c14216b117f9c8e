"""Stress-strain curves of standing columns under a plate, one panel per mu, coloured by
S_i / S_c (the main study's transition S_c; compression_peak.spacing_over_s_c). Strings
solid, rigid rings dashed, a helix (its pitch as S_i) dash-dotted; the strain is
negative while the plate is still above the grains. Columns that had fallen before the
plate came are left out."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from ..kinds.compression import forms
from . import style as st
from .compression_peak import spacing_over_s_c

LINES = {"strings": "-", "rigid_rings": "--", "helix": "-."}


def render(out, style, data, critical):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    x = spacing_over_s_c(ds, xr.load_dataset(critical))
    mus = np.unique(ds["mu"].values)
    form = forms(ds)
    fig, axes = st.figure(s, ncols=len(mus))
    axes = np.atleast_1d(axes)
    cmap = st.colormap(s)
    finite = x[np.isfinite(x)]
    lo, hi = (finite.min(), finite.max()) if len(finite) else (0.0, 1.0)
    for ax, mu in zip(axes, mus, strict=True):
        for k in np.flatnonzero(ds["mu"].values == mu):
            e, sig = ds["strain"].values[k], ds["stress"].values[k]
            ok = np.isfinite(e) & np.isfinite(sig) & (sig > 0)
            if not ok.any():
                continue
            if not int(ds["stood"][k]):
                continue  # fell before the plate came: a heap, not a column
            col = cmap((x[k] - lo) / (hi - lo) if np.isfinite(x[k]) and hi > lo else 0.5)
            ax.plot(e[ok], sig[ok], LINES[form[k]], color=col, lw=0.8)
        ax.axhline(1e5, color="k", lw=0.6, ls=":")
        ax.set_yscale("log")
        ax.set_title(f"$\\mu$ = {mu:g}")
        ax.set_xlabel("plate strain")
    axes[0].set_ylabel("plate stress [Pa]")
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(lo, hi))
    shown = [{"rigid_rings": "dashed: rigid rings", "helix": "dash-dotted: a helix"}[f]
             for f in ("rigid_rings", "helix") if (form == f).any()]
    fig.colorbar(sm, ax=axes, label=r"$S_i/S_c$" + (f" ({'; '.join(shown)})" if shown else ""))
    st.save(fig, out, s)

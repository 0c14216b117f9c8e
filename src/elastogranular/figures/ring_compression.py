"""Ring pinched by two point forces: F l^2/EI vs Delta/l against the Euler-Bernoulli ring."""

from __future__ import annotations

import numpy as np
import xarray as xr

from .. import ring_theory
from . import style as st


def render(out, style, data):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    fig, ax = st.figure(s)
    f = ds["F_l2_over_EI"].values
    fine = np.geomspace(max(f.min() / 2, 0.1), f.max() * 1.05, 80)
    ax.plot(ring_theory.elastica_curve(fine), fine, "k-", lw=1, label="elastica (theory)")
    ax.plot(ring_theory.small_deflection(fine), fine, "k--", lw=0.8,
            label="small deflection (theory)")
    ax.plot(ds["Delta_over_l"], f, "o", ms=3.5, mfc="white", mec="C3",
            label=f"LAMMPS loop ({int(ds.attrs['n_beads'])} beads)")
    ax.set_xlabel(r"$\Delta/l$")
    ax.set_ylabel(r"$F l^2/EI$")
    ax.set_xlim(0, None)
    ax.set_ylim(0, None)
    err = 100 * ds.attrs["max_abs_relative_error"]
    ax.text(0.97, 0.05, f"max |error| vs elastica: {err:.1f} %",
            transform=ax.transAxes, ha="right", fontsize=s["font_size"] - 1)
    ax.legend(loc="upper left", frameon=False)
    st.save(fig, out, s)

"""S_c/d vs alpha over (B, rho_g) in the form of the paper's Fig. 2c: the main study and the
beta_he sweep, coloured by B/rho, with the friction branch and each line's bending branch.

These are simulations (the paper's Fig. 2c is too); both estimates with their intervals,
bounds as arrows (critical_vs_alpha.draw)."""

from __future__ import annotations

import xarray as xr

from . import critical_vs_alpha
from . import style as st


def render(out, style, critical, sweep):
    s = st.setup(style)
    fig, ax = st.figure(s)
    critical_vs_alpha.draw(fig, ax, s, [xr.load_dataset(critical), xr.load_dataset(sweep)])
    ax.set_title("simulations", fontsize=s["font_size"])
    st.save(fig, out, s)

"""S_c/d vs alpha coloured by B/rho, with the theory's friction and bending branches.

Both readings of S_c: by height at each line's gamma (diamonds) and by escape (open
squares), with their censored-MLE intervals; a bound is an arrow from the bound. Where the
pile's measured angle of repose is in the dataset the points stand at it, as the paper
plots them (the theory curves are functions of alpha, so they give the theory at it), and
grey markers show the height reading at arctan mu beside them."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.colors import LogNorm

from .. import theory
from . import style as st


def render(out, style, heights=None, critical=None):
    s = st.setup(style)
    fig, ax = st.figure(s)
    draw(fig, ax, s, [xr.load_dataset(critical)])
    st.save(fig, out, s)


def draw(fig, ax, s, datasets) -> None:
    """Every (B, rho_g) line of the critical_spacing datasets, coloured by B/rho, with its
    bending branch; the friction branch in black (one for all: it has no B)."""
    lines = [(c, B) for c in datasets for B in c["B"].values]
    ratio = np.array([B / c.attrs["theory_rho_g"] for c, B in lines])
    lo, hi = ratio.min(), ratio.max()
    single = hi <= lo * 1.5  # one B/rho: a legend entry, not a colour bar
    if single:
        lo, hi = lo / 3, hi * 3
    norm = LogNorm(vmin=lo, vmax=hi)
    cmap = st.colormap(s)
    mu_max = max(float(c["mu"].max()) for c in datasets)
    a_meas = [np.nanmax(c["alpha_measured"].values) for c in datasets
              if "alpha_measured" in c and np.isfinite(c["alpha_measured"].values).any()]
    a_max = max([np.degrees(np.arctan(max(0.6, mu_max * 1.1)))] + [a + 2 for a in a_meas])
    a_line = np.linspace(0, a_max, 200)
    ax.plot(a_line, theory.branches(np.radians(a_line), 1.0, 1, 1, 1, 1, 1)["S_c_f_over_d"],
            "k-", lw=1.6, label="$S_c^f$")  # no B in the friction branch
    for n, ((c, B), r) in enumerate(zip(lines, ratio, strict=True)):
        col = cmap(norm(r))
        geo = [c.attrs[f"theory_{k}"] for k in ("rho_g", "g", "H_i", "R_mold", "h")]
        th = theory.branches(np.radians(a_line), B, *geo)
        ax.plot(a_line, th["S_c_B_over_d"], "-", lw=0.8, color=col,
                label=f"$S_c^B$, B/ρ = {r:.2g}" if len(lines) <= 3 else None)
        sub = c.sel(B=B)
        a_mu = sub["alpha"].values
        a_meas = sub["alpha_measured"].values if "alpha_measured" in sub else np.nan * a_mu
        measured = np.isfinite(a_meas)
        a = np.where(measured, a_meas, a_mu)
        if measured.any():
            grey = {k: (v[measured] if k != "label" else v)
                    for k, v in st.estimate(sub, "height").items()}
            st.draw_estimate(ax, a_mu[measured], grey, color="0.6", marker="D", filled=False,
                             label="by height, at arctan μ" if n == 0 else None, ms=3)
        st.draw_estimate(ax, a - 0.4, st.estimate(sub, "height"), color=col, marker="D",
                         label="by height at the line's γ" if n == 0 else None)
        st.draw_estimate(ax, a + 0.4, st.estimate(sub, "escape"), color=col, marker="s",
                         filled=False, label="by escape" if n == 0 else None)
    if not single:
        sm = st.plt.cm.ScalarMappable(norm=norm, cmap=cmap)
        fig.colorbar(sm, ax=ax, label=r"$B/\rho$ (J m$^3$ kg$^{-1}$)")
    any_measured = any("alpha_measured" in c and np.isfinite(c["alpha_measured"].values).any()
                       for c in datasets)
    ax.set_xlabel(r"$\alpha$: measured angle of repose, else $\arctan\mu$ (degrees)"
                  if any_measured
                  else r"$\alpha = \arctan\mu$ (degrees)")
    ax.set_ylabel("$S_c/d$")
    ax.set_ylim(bottom=0)
    ax.legend(loc="upper left", frameon=False)

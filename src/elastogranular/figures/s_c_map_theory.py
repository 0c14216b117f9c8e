"""Simulated S_c/d against the theory's over (B, rho_g): the main study and the beta_he
sweep, coloured by 1/beta_he, filled where the friction branch controls, open where bending
does. The paper's Fig. 4f plots experiments in this form; this figure plots simulations:
the transition estimate with its interval, bounds as arrows. The theory is taken at a
line's measured angle of repose where its dataset has one (the paper's x axis), else at
arctan mu."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.colors import LogNorm

from . import style as st


def render(out, style, critical, sweep):
    s = st.setup(style)
    fig, ax = st.figure(s)
    data = [xr.load_dataset(critical), xr.load_dataset(sweep)]
    inv = np.concatenate([1 / np.ravel(c["beta_he"].values) for c in data])
    norm = LogNorm(vmin=inv.min() / 1.5, vmax=inv.max() * 1.5)
    cmap = st.colormap(s)
    top = 0.0
    labelled = set()
    measured = False
    for c in data:
        e_all = st.estimate(c, "transition")
        x_all = c["theory_S_c_over_d"].values
        if "theory_S_c_at_alpha_measured_over_d" in c:
            xm = c["theory_S_c_at_alpha_measured_over_d"].values
            measured |= bool(np.isfinite(xm).any())
            x_all = np.where(np.isfinite(xm), xm, x_all)
        br_all = c["theory_branch"].values.astype(str)
        beta = np.broadcast_to(c["beta_he"].values, x_all.shape)
        for idx in np.ndindex(x_all.shape):
            e = {k: (v[idx] if k != "label" else v) for k, v in e_all.items()}
            branch = br_all[idx]
            lab = f"{branch} controls" if branch not in labelled else None
            labelled.add(branch)
            st.draw_estimate(ax, [x_all[idx]], {k: np.atleast_1d(v) if k != "label" else v
                                                for k, v in e.items()},
                             color=cmap(norm(1 / beta[idx])), marker="o",
                             filled=branch == "friction", label=lab)
            top = np.nanmax([top, x_all[idx], e["hi"], e["value"], e["bound_value"]])
    top = 1.15 * top if top > 0 else 2.0
    ax.plot([0, top], [0, top], "k--", lw=0.8, label="$y=x$")
    ax.set_xlim(0, top)
    ax.set_ylim(0, top)
    ax.set_xlabel(r"theory $S_c/d=\max(3\sin\alpha, (2\sin\alpha+1)/(1+2\beta_{he}))$"
                  + ("\n" + r"at the measured $\alpha$ where measured, else $\arctan\mu$"
                     if measured else ""))
    ax.set_ylabel("simulated $S_c/d$ (transition)")
    sm = st.plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=ax, label=r"$1/\beta_{he}$")
    ax.set_title("simulations (the paper's Fig. 4f: experiments)", fontsize=s["font_size"])
    ax.legend(loc="upper left", frameon=False)
    st.save(fig, out, s)

"""Simulated S_c/d vs theory S_c/d, y = x line, filled by controlling branch.

The paper's Fig. 4f plots experiments; this plots the simulations: both readings of S_c
(by height at each line's gamma, by escape) with their intervals, bounds as arrows. The
theory is taken at the measured angle of repose where the dataset has it (the paper's
x axis), else at arctan mu."""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import style as st


def render(out, style, heights=None, critical=None):
    s = st.setup(style)
    c = xr.load_dataset(critical)
    fig, ax = st.figure(s)
    x = c["theory_S_c_over_d"].values.ravel()
    measured = "theory_S_c_at_alpha_measured_over_d" in c and np.isfinite(
        c["theory_S_c_at_alpha_measured_over_d"].values).any()
    if measured:
        xm = c["theory_S_c_at_alpha_measured_over_d"].values.ravel()
        x = np.where(np.isfinite(xm), xm, x)
    br = c["theory_branch"].values.ravel()
    beta = np.broadcast_to(c["beta_he"].values, c["S_c_over_d"].shape).ravel()
    ys = [x]
    for which, col, mk in (("height", "C0", "D"), ("escape", "C1", "s")):
        e = {k: (np.ravel(v) if k != "label" else v) for k, v in st.estimate(c, which).items()}
        ys += [e["value"], e["hi"], e["bound_value"]]
        for name, filled in (("friction", True), ("bending", False)):
            m = br == name
            if m.any():
                st.draw_estimate(ax, x[m], {k: (v[m] if k != "label" else v)
                                            for k, v in e.items()}, color=col, marker=mk,
                                 filled=filled, label=f"{which}, {name}")
    allv = np.concatenate(ys)
    finite = np.isfinite(allv)
    top = 1.15 * np.nanmax(allv[finite]) if finite.any() else 2.0
    ax.plot([0, top], [0, top], "k--", lw=0.8, label="$y=x$")
    ax.set_xlim(0, top)
    ax.set_ylim(0, top)
    ax.set_xlabel("theory $S_c/d$ at " + ("the measured $\\alpha$" if measured
                                           else r"$\alpha=\arctan\mu$"))
    ax.set_ylabel("simulated $S_c/d$")
    ax.text(0.98, 0.03, f"$1/\\beta_{{he}}$ = {', '.join(f'{1 / b:.2g}' for b in np.unique(beta))}",
            transform=ax.transAxes, ha="right", va="bottom", fontsize=s["font_size"] - 1)
    # beside the axes (constrained layout makes room), so that no point hides behind it
    fig.legend(loc="outside right upper", frameon=False, fontsize=s["font_size"] - 2,
               title="S_c by (branch)", title_fontsize=s["font_size"] - 2)
    st.save(fig, out, s)

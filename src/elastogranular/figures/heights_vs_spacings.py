"""H_f/H_i vs N_S per (mu, B) with the Appendix-A fit and the gamma line (paper's Fig. 6).

Stars: the transition S_c (as N_S = H_i/S_c at gamma) with its interval."""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import style as st


def render(out, style, heights=None, critical=None):
    s = st.setup(style)
    h = xr.load_dataset(heights)
    c = xr.load_dataset(critical)
    gamma = float(c.attrs["gamma"])
    nB = h.sizes["B"]
    fig, axes = st.figure(s, ncols=nB)
    axes = np.atleast_1d(axes)
    cmap = st.colormap(s)
    mus = h["mu"].values
    for j, ax in enumerate(axes):
        B = h["B"].values[j]
        for i, mu in enumerate(mus):
            col = cmap(i / max(len(mus) - 1, 1))
            sub = h.sel(mu=mu, B=B)
            x, y = sub["N_S"].values.ravel(), sub["H_f_over_H_i"].values.ravel()
            collapsed = y < gamma
            ax.plot(x[collapsed], y[collapsed], "o", color=col, ms=3.5,
                    label=f"$\\mu$={mu:.2f}")
            ax.plot(x[~collapsed], y[~collapsed], "o", mfc="none", color=col, ms=3.5)
            cc = c.sel(mu=mu, B=B)
            a, b = float(cc["intercept"]), float(cc["slope"])
            if np.isfinite(float(cc["S_c_over_d"])):
                # the fit line, from the data to its crossing of gamma (capped at 2x the data)
                x_end = min((gamma - a) / b, 2 * np.nanmax(x))
                xs = np.linspace(np.nanmin(x[collapsed]), x_end, 20)
                ax.plot(xs, a + b * xs, "-", color=col, lw=1)
            # The transition S_c as N_S at gamma, with its interval (a star on the line).
            tr = float(cc["S_c_transition_over_d"])
            if np.isfinite(tr):
                H_d = np.nanmean(sub["N_S"].values * sub["S_i"].values[:, None])
                lo, hi = (float(cc[f"S_c_transition_{k}_over_d"]) for k in ("lo", "hi"))
                xerr = [[H_d / tr - H_d / hi], [H_d / lo - H_d / tr]] if np.isfinite(lo) else None
                ax.errorbar([H_d / tr], [gamma], xerr=xerr, fmt="*", ms=6, color=col,
                            mec="k", mew=0.3, capsize=1.5, lw=0.8,
                            label="transition $S_c$" if i == 0 and j == 0 else None)
        ax.axhline(gamma, color="k", ls="--", lw=0.8)
        ax.text(0.02, gamma + 0.02, f"$\\gamma$ = {gamma:g}", transform=ax.get_yaxis_transform(),
                fontsize=s["font_size"] - 1)
        ax.set_xlabel("number of spacings $N_S = H_i/S_i$")
        ax.set_title(f"B = {B:.3g} J", fontsize=s["font_size"])
        ax.set_ylim(0, 1.1)
    axes[0].set_ylabel("$H_f/H_i$")
    axes[0].legend(loc="lower right", frameon=False, title="filled: $H_f<\\gamma H_i$ (fitted)",
                   title_fontsize=s["font_size"] - 1)
    st.save(fig, out, s)

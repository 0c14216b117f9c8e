"""Tall columns on a pedestal: the column's height during the mold removal over S_c N_S
(the paper's Fig. 5b, left). It tends to 1 if every spacing closes to S_c.

S_c is the main study's S_c by escape at the same mu and B; where it only bounds S_c
(S_c < b) the curve is drawn over b, and is then a lower bound of H / (S_c N_S) (dotted).
Line style: the initial spacing S_i.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from .. import findings_pedestal as fp
from . import style as st

STYLES = ("-", "--", "-.", ":")


def render(out, style, data, critical):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    fp.check(ds)
    c = xr.load_dataset(critical)
    fig, ax = st.figure(s)
    mus = np.unique(ds["mu"].values)
    spacings = np.unique(ds["S_i"].values)
    seen = set()
    for k in np.flatnonzero(ds["status"].values == "ok"):
        mu, B, S = (float(ds[v][k]) for v in ("mu", "B", "S_i"))
        sc = fp.s_c(c, mu, B, "S_c_escape")
        bound = not np.isfinite(sc["value"])
        norm = sc["bound_value"] if bound else sc["value"]
        t = ds["height_time"].values[k]
        H = ds["H_top_over_d"].values[k] / (norm * float(ds["N_S"][k]))
        key = (mu, S)
        lab = None
        if key not in seen:
            seen.add(key)
            what = f"$S_c$<{norm:.2f}d" if bound else f"$S_c$={norm:.2f}d"
            lab = f"$\\mu$={mu:g} ({what}), $S_i$={S:g}d"
        ls = ":" if bound else STYLES[int(np.searchsorted(spacings, S)) % len(STYLES)]
        ax.plot(t, H, ls, color=f"C{int(np.searchsorted(mus, mu))}", lw=0.8, label=lab)
    ax.axhline(1.0, color="k", lw=0.6, ls=":")
    ax.set_xlabel("simulated time [s]")
    ax.set_ylabel(r"$H / (S_c N_S)$")
    ax.legend(loc="upper right", frameon=False, fontsize="x-small")
    st.save(fig, out, s)

"""A helix column uncoiled turn by turn: its height against time, and the height lost
(cumulative, in pitches) against the turns released; the diagonal is one layer a turn."""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import style as st


def render(out, style, data):
    s = st.setup(style)
    ds = xr.load_dataset(data)
    fig, (ax, bx) = st.figure(s, ncols=2)
    ok = np.flatnonzero(ds["status"].values == "ok")
    mus = np.unique(ds["mu"].values)
    for k in ok:
        x = ds.isel(run=k)
        col = f"C{int(np.searchsorted(mus, float(x['mu'])))}"
        lab = f"$\\mu$={float(x['mu']):g}, P={float(x['pitch_over_d']):g}d, s{int(x['seed'])}"
        ax.plot(x["time"], x["H_top_over_d"], color=col, lw=0.8, label=lab)
        tr = x["release_time"].values
        tr = tr[np.isfinite(tr)]
        ax.plot(tr, np.interp(tr, x["time"].values, x["H_top_over_d"].values), "|",
                color=col, ms=4)
        drop = np.nan_to_num(x["drop_over_pitch"].values[:len(tr)])
        bx.step(np.arange(len(tr) + 1), np.concatenate([[0], np.cumsum(drop)]), where="post",
                color=col, lw=0.8)
    n = int(np.nanmax(ds["turns_released"].values[ok])) if len(ok) else 1
    bx.plot([0, n], [0, n], "k:", lw=0.6)
    ax.set_xlabel("simulated time [s]")
    ax.set_ylabel("column top / d")
    ax.legend(loc="lower left", frameon=False, fontsize="x-small")
    bx.set_xlabel("turns released")
    bx.set_ylabel("height lost / pitch")
    st.save(fig, out, s)

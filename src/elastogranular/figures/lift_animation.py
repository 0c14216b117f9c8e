"""An animation of one mold lift (GIF): the column from the filled mold to rest.

Frames come from the trajectory the run's record holds (numerics dump_every > 0), drawn with the
matplotlib disc renderer of snapshots.py; the mold's rim is drawn while it rises.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FuncAnimation, PillowWriter

from .. import record, snapshots
from . import style as st


def render(out, style, records, renderer="matplotlib"):
    s = st.setup(style)
    path = Path(records.split(",")[0] if isinstance(records, str) else records[0])
    rec = record.read(path)
    p = {k[len("param_"):]: v for k, v in rec.attrs.items() if k.startswith("param_")}
    R, H = float(p["R_mold"]), float(rec["H_i"])
    starts = json.loads(rec.attrs["phase_start_times"])
    t_relax_end = float(starts.get("lift", np.nan))
    # from the trimmed, filled mold (relax) to the end: the pour is not part of the lift
    frames = [f for f in snapshots.frames(rec) if f[0] >= starts.get("relax", 0.0)]
    if "z_mold" in rec:  # the rim as recorded (a staged lift's steps and holds)
        def rim_at(t):
            return float(np.interp(t, rec["time"].values, rec["z_mold"].values))
    else:  # records from before the rim was recorded: a continuous lift
        def rim_at(t):
            return ((t - t_relax_end) * float(p["lift_speed"])
                    if np.isfinite(t_relax_end) and t >= t_relax_end else np.nan)
    fig, ax = plt.subplots(figsize=(s["width_in"], s["width_in"] * 0.75), constrained_layout=True)
    window = (2.5 * R, -0.02 * H, 1.1 * H)

    def draw(k):
        ax.clear()
        t, part = frames[k]
        snapshots.render_matplotlib(part, ax, window)
        ax.set_title(f"$\\mu$ = {float(p['mu']):g}, $S_i$ = {float(p['S_i']):g} d:  "
                     f"t = {t:.2f} s", fontsize=s["font_size"])
        rim = rim_at(t)
        if np.isfinite(rim):
            if rim < 1.1 * H:
                ax.plot([-R, -R], [rim, 1.1 * H], "k-", lw=1)
                ax.plot([R, R], [rim, 1.1 * H], "k-", lw=1)
        return []

    anim = FuncAnimation(fig, draw, frames=len(frames), blit=False)
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    anim.save(f"{out}.gif", writer=PillowWriter(fps=12), dpi=min(s["dpi"], 120))
    plt.close(fig)

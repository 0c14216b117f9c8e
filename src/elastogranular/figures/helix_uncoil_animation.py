"""An animation of one helix column uncoiled turn by turn (GIF), from the standing column
to the end: the frames of the trajectory its record holds (the helix_uncoil block's
numerics dump_every > 0), drawn with the matplotlib disc renderer of snapshots.py."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FuncAnimation, PillowWriter

from .. import record, snapshots
from ..kinds.helix_uncoil import releases
from . import style as st


def render(out, style, records, renderer="matplotlib"):
    s = st.setup(style)
    path = Path(records.split(",")[0] if isinstance(records, str) else records[0])
    rec = record.read(path)
    R, H = float(rec.attrs["param_R_mold"]), float(rec["H_i"])
    t_rel, _ = releases(rec)
    # from just before the first release: the pour, lift and settle are the lift's story
    frames = [f for f in snapshots.frames(rec) if f[0] >= t_rel[0] - 0.1]
    fig, ax = plt.subplots(figsize=(s["width_in"] * 0.6, s["width_in"] * 0.75),
                           constrained_layout=True)
    window = (1.6 * R, -0.02 * H, 1.05 * H)

    def draw(k):
        ax.clear()
        t, part = frames[k]
        snapshots.render_matplotlib(part, ax, window)
        off = int(np.sum(t_rel <= t))
        ax.set_title(f"$\\mu$ = {float(rec.attrs['param_mu']):g}, pitch "
                     f"{float(rec.attrs['param_S_i']):g} d: {off} turns off\n"
                     f"t = {t:.2f} s", fontsize=s["font_size"])
        return []

    anim = FuncAnimation(fig, draw, frames=len(frames), blit=False)
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    # a committed file: a modest resolution keeps it near a megabyte
    anim.save(f"{out}.gif", writer=PillowWriter(fps=12), dpi=min(s["dpi"], 80))
    plt.close(fig)

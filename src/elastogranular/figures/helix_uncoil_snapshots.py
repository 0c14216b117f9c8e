"""The helix column as it is uncoiled (the paper's Fig. 5c): side views of one run just
before each of a few releases, and at the end, with the turns released so far.

Frames come from the trajectory the run's record holds (the helix_uncoil block's numerics
dump_every > 0), drawn with the matplotlib disc renderer of snapshots.py (grains sand,
the helix red).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import record, snapshots
from ..kinds.helix_uncoil import releases
from . import style as st

PANELS = 8  # the standing column, releases spread evenly, the end


def release_frames(rec, panels: int = PANELS) -> list[tuple[str, float, dict]]:
    """(label, time, particles) of the frames just before evenly spread releases (the first
    is the standing column) and of the last frame."""
    frames = list(snapshots.frames(rec))
    times = np.array([t for t, _ in frames])
    t_rel, end = releases(rec)
    picks = np.unique(np.linspace(0, len(t_rel) - 1, panels - 1).round().astype(int))
    out = []
    for j in picks:
        k = max(int(np.searchsorted(times, t_rel[j], side="right")) - 1, 0)
        out.append((f"{j} turns off" if j else "standing", times[k], frames[k][1]))
    out.append((f"{len(t_rel)} turns off", times[-1], frames[-1][1]))
    return out


def render(out, style, records, renderer="matplotlib"):
    import matplotlib.pyplot as plt

    s = st.setup(style)
    path = Path(records.split(",")[0] if isinstance(records, str) else records[0])
    rec = record.read(path)
    R, H, d = (float(rec.attrs["param_R_mold"]), float(rec["H_i"]),
               float(rec.attrs["param_d"]))
    shots = release_frames(rec)
    window = (1.6 * R, -0.02 * H, 1.05 * H)
    ncols = min(4, len(shots))
    nrows = -(-len(shots) // ncols)
    panel_w = 2 * s["width_in"] / ncols
    panel_h = panel_w * (window[2] - window[1]) / (2 * window[0]) + 0.4
    fig, grid = plt.subplots(nrows, ncols, figsize=(2 * s["width_in"], panel_h * nrows),
                             constrained_layout=True, squeeze=False)
    for ax in grid.ravel()[len(shots):]:
        ax.axis("off")
    for ax, (label, t, part) in zip(grid.ravel(), shots, strict=False):
        snapshots.render_matplotlib(part, ax, window)
        g = part["type"] != snapshots.BEAD
        top = float(np.max(part["xyz"][g, 2] + part["radius"][g] / 2)) if g.any() else 0.0
        ax.set_title(f"{label}: H = {top / d:.1f} d\nt = {t:.2f} s", fontsize=s["font_size"])
    fig.suptitle(f"$\\mu$ = {float(rec.attrs['param_mu']):g}, pitch "
                 f"{float(rec.attrs['param_S_i']):g} d, seed {int(rec.attrs['param_seed'])}",
                 fontsize=s["font_size"])
    st.save(fig, out, s)

"""Final columns across S_i, standing to collapsed, loops drawn apart from grains (Fig. 1a).

Rendered headless from the final particles each run's record holds (snapshots.py): OVITO
when available (renderer 'auto' or 'ovito'), else discs in a front view with matplotlib.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from .. import record, snapshots
from . import style as st


def render(out, style, records, renderer="auto"):
    s = st.setup(style)
    paths = [Path(p) for p in records.split(",")] if isinstance(records, str) else records
    recs = [record.read(p) for p in paths]
    order = np.argsort([float(r.attrs["param_S_i"]) for r in recs])
    recs = [recs[i] for i in order]
    dumps = [snapshots.particles(r) for r in recs]
    R = float(recs[0].attrs["param_R_mold"])
    z1 = 1.05 * max(float(r["H_i"]) for r in recs)
    reach = max(np.abs(d["xyz"][:, :2]).max() for d in dumps)
    window = (min(max(1.3 * R, reach), 2.5 * R), -0.02 * z1, z1)
    use_ovito = renderer == "ovito" or (renderer == "auto" and snapshots.ovito_available())
    import matplotlib.pyplot as plt

    # at most 3 panels a row, two journal columns wide: the titles stay readable
    ncols = min(3, len(recs))
    nrows = -(-len(recs) // ncols)
    panel_w = 2 * s["width_in"] / ncols
    panel_h = panel_w * (window[2] - window[1]) / (2 * window[0]) + 0.45
    fig, grid = plt.subplots(nrows, ncols, figsize=(2 * s["width_in"], panel_h * nrows + 0.3),
                             constrained_layout=True, squeeze=False)
    for ax in grid.ravel()[len(recs):]:
        ax.axis("off")
    axes = grid.ravel()[:len(recs)]
    used = "matplotlib"
    with tempfile.TemporaryDirectory() as tmp:
        for k, (ax, dump, rec) in enumerate(zip(axes, dumps, recs, strict=True)):
            if use_ovito:
                try:
                    import matplotlib.image as mpimg

                    png = Path(tmp) / f"c{k}.png"
                    aspect = 2 * window[0] / (window[2] - window[1])
                    snapshots.render_ovito(dump, png, window, (int(400 * aspect), 400))
                    ax.imshow(mpimg.imread(png))
                    ax.axis("off")
                    used = "ovito"
                except Exception:  # noqa: BLE001  (no Vulkan driver: fall back, say so)
                    if renderer == "ovito":
                        raise
                    use_ovito = False
            if not use_ovito:
                snapshots.render_matplotlib(dump, ax, window)
            ax.set_title(f"$S_i$ = {float(rec.attrs['param_S_i']):g} d, "
                         f"$H_f/H_i$ = {float(rec['H_f_over_H_i']):.2f}",
                         fontsize=s["font_size"])
    fig.suptitle(f"$\\mu$ = {float(recs[0].attrs['param_mu']):g}, B = "
                 f"{float(recs[0].attrs['param_B']):g} J, seed {int(recs[0].attrs['param_seed'])}"
                 f" (rendered with {used})", fontsize=s["font_size"])
    st.save(fig, out, s)

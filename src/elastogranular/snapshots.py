"""Images of final columns from the particles run records hold, headless (Fig. 1a).

Two renderers:
- ``ovito``: OVITO's Python module (``pip install -e '.[render]'``), ray-traced spheres
  with its Tachyon renderer; it needs a Vulkan loader and driver, which need no GPU
  (Debian: ``apt install libvulkan1 mesa-vulkan-drivers``);
- ``matplotlib``: every particle drawn as a disc of its true radius in a front view
  (x-z plane), far ones first and shaded by depth; exact sizes, no 3-D toolkit.
``auto`` takes OVITO when it imports and renders, else matplotlib. Grains are sand-coloured,
loop beads red, so loops read distinctly from grains.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from .scene import BEAD

GRAIN_RGB = (0.80, 0.68, 0.48)
BEAD_RGB = (0.80, 0.10, 0.10)


def particles(rec: xr.Dataset) -> dict[str, np.ndarray]:
    """Final positions, radii and types of a run, from its record."""
    return {"xyz": rec["final_position"].values, "radius": rec["particle_radius"].values,
            "type": rec["particle_type"].values.astype(int)}


def frames(rec: xr.Dataset):
    """(simulated time, particles) for each trajectory frame a record holds."""
    if "traj_position" not in rec:
        raise ValueError("the record holds no trajectory: run it with numerics dump_every > 0")
    for k, t in enumerate(rec["frame"].values):
        typ = rec["traj_type"].values[k].astype(int)
        on = typ > 0
        yield float(t), {"xyz": rec["traj_position"].values[k][on],
                         "radius": rec["traj_radius"].values[k][on], "type": typ[on]}


def write_dump(part: dict[str, np.ndarray], path: str | Path) -> Path:
    """A LAMMPS custom dump of one particle set (what OVITO imports)."""
    xyz, n = part["xyz"], len(part["type"])
    lo, hi = xyz.min(axis=0) - 1e-3, xyz.max(axis=0) + 1e-3
    lines = ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", str(n),
             "ITEM: BOX BOUNDS mm mm mm",
             *(f"{a:.9g} {b:.9g}" for a, b in zip(lo, hi, strict=True)),
             "ITEM: ATOMS id type x y z radius"]
    lines += [f"{i + 1} {t} {x:.9g} {y:.9g} {z:.9g} {r:.9g}" for i, (t, (x, y, z), r) in
              enumerate(zip(part["type"], xyz, part["radius"], strict=True))]
    Path(path).write_text("\n".join(lines) + "\n")
    return Path(path)


def render_matplotlib(dump, ax, window: tuple[float, float, float]) -> None:
    """Draw one column on ``ax`` in a front view; window = (half width, z_min, z_max).
    ``dump`` is a particles() dict."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle

    p = dump
    xyz, r, t = p["xyz"], p["radius"], p["type"]
    order = np.argsort(-xyz[:, 1])  # camera at -y: far (large y) first
    y = xyz[:, 1]
    span = max(np.ptp(y), 1e-12)
    shade = 1.0 - 0.45 * (y - y.min()) / span  # far is darker
    cols = np.where((t == BEAD)[:, None], np.array(BEAD_RGB), np.array(GRAIN_RGB))
    cols = np.clip(cols * shade[:, None], 0, 1)
    circles = [Circle((xyz[i, 0], xyz[i, 2]), r[i]) for i in order]
    pc = PatchCollection(circles, facecolors=cols[order], edgecolors=(0, 0, 0, 0.35),
                         linewidths=0.15)
    ax.add_collection(pc)
    w, z0, z1 = window
    ax.set_xlim(-w, w)
    ax.set_ylim(z0, z1)
    ax.set_aspect("equal")
    ax.axis("off")


def render_ovito(dump: dict[str, np.ndarray], png: str | Path, window: tuple[float, float, float],
                 size: tuple[int, int]) -> None:
    """Ray-traced front view of one particle set (OVITO, Tachyon renderer) into ``png``."""
    from ovito.io import import_file
    from ovito.vis import TachyonRenderer, Viewport

    def colour(frame, data):
        for ptype in data.particles_.particle_types_.types_:
            ptype.color = BEAD_RGB if ptype.id == BEAD else GRAIN_RGB
        data.cell_.vis.enabled = False

    pipe = import_file(str(write_dump(dump, Path(png).with_suffix(".dump"))))
    pipe.modifiers.append(colour)
    pipe.add_to_scene()
    w, z0, z1 = window
    vp = Viewport(type=Viewport.Type.Front, fov=(z1 - z0) / 2,
                  camera_pos=(0, -1, (z0 + z1) / 2), camera_dir=(0, 1, 0))
    try:
        vp.render_image(filename=str(png), size=size, background=(1, 1, 1),
                        renderer=TachyonRenderer(ambient_occlusion=False))
    finally:
        pipe.remove_from_scene()


def ovito_available() -> bool:
    try:
        import ovito  # noqa: F401
    except ImportError:
        return False
    return True

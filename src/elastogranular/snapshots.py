"""Images of final columns from LAMMPS dumps, headless (the paper's Fig. 1a).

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

from .lammps_input import BEAD, read_dump, read_dumps

GRAIN_RGB = (0.80, 0.68, 0.48)
BEAD_RGB = (0.80, 0.10, 0.10)


def _particles(d: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    return {"xyz": np.column_stack([d["x"], d["y"], d["z"]]), "radius": d["radius"],
            "type": d["type"].astype(int)}


def frames(path: str | Path):
    """(timestep, particles) for each frame of a trajectory dump."""
    for step, d in read_dumps(path):
        yield step, _particles(d)


def particles(dump: str | Path) -> dict[str, np.ndarray]:
    """Positions, radii and types from a dump (custom, OVITO-readable)."""
    return _particles(read_dump(dump))


def render_matplotlib(dump, ax, window: tuple[float, float, float]) -> None:
    """Draw one column on ``ax`` in a front view; window = (half width, z_min, z_max).
    ``dump`` is a dump file or a particles() dict."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle

    p = dump if isinstance(dump, dict) else particles(dump)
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


def render_ovito(dump: str | Path, png: str | Path, window: tuple[float, float, float],
                 size: tuple[int, int]) -> None:
    """Ray-traced front view of one column (OVITO, Tachyon renderer), written to ``png``."""
    from ovito.io import import_file
    from ovito.vis import TachyonRenderer, Viewport

    def colour(frame, data):
        for ptype in data.particles_.particle_types_.types_:
            ptype.color = BEAD_RGB if ptype.id == BEAD else GRAIN_RGB
        data.cell_.vis.enabled = False

    pipe = import_file(str(dump))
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

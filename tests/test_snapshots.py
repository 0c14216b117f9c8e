"""Column snapshots: particles drawn at their true size, loops apart from grains."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from elastogranular import snapshots  # noqa: E402


def write_dump(path, grains, beads, d=0.01, h=0.002):
    rows = [(1, 0, *g, d / 2) for g in grains] + [(2, 1, *b, h / 2) for b in beads]
    lines = ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", str(len(rows)),
             "ITEM: BOX BOUNDS mm mm mm", "-0.1 0.1", "-0.1 0.1", "0 0.2",
             "ITEM: ATOMS id type mol x y z radius"]
    lines += [f"{i + 1} {t} {m} {x} {y} {z} {r}" for i, (t, m, x, y, z, r) in enumerate(rows)]
    path.write_text("\n".join(lines) + "\n")
    return path


def column(tmp_path):
    grains = [(0.0, 0.0, 0.005 + 0.01 * k) for k in range(5)]
    phi = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    beads = [(0.012 * np.cos(p), 0.012 * np.sin(p), 0.02) for p in phi]
    return write_dump(tmp_path / "final.dump", grains, beads)


def test_matplotlib_renderer_draws_every_particle_at_its_size(tmp_path):
    dump = column(tmp_path)
    fig, ax = plt.subplots()
    snapshots.render_matplotlib(dump, ax, (0.03, 0.0, 0.06))
    (pc,) = ax.collections
    assert len(pc.get_paths()) == 45
    radii = sorted({round(float(np.ptp(p.vertices[:, 0])) / 2, 6)
                    for p in pc.get_paths()})
    assert radii[0] == pytest.approx(0.001, rel=0.05) and radii[-1] == pytest.approx(0.005,
                                                                                      rel=0.05)
    cols = pc.get_facecolors()[:, :3]
    red = (cols[:, 0] > 0.4) & (cols[:, 1] < 0.15)
    assert red.sum() == 40  # the beads, and only they, are red
    plt.close(fig)


@pytest.mark.skipif(not snapshots.ovito_available(), reason="OVITO not installed ([render])")
def test_ovito_renderer_writes_an_image_with_grains_and_loops(tmp_path):
    png = tmp_path / "c.png"
    snapshots.render_ovito(column(tmp_path), png, (0.03, 0.0, 0.06), (120, 120))
    img = mpimg.imread(png)[..., :3]
    red = (img[..., 0] > 0.45) & (img[..., 1] < 0.15) & (img[..., 2] < 0.15)
    sand = (img[..., 0] > 0.5) & (img[..., 1] > 0.35) & (img[..., 2] < 0.45) & ~red
    assert red.sum() > 20 and sand.sum() > 100

"""Column snapshots: particles drawn at their true size, loops apart from grains."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from elastogranular import lammps_output, snapshots  # noqa: E402


def column():
    """Five grains stacked on the axis and one ring of 40 beads around them."""
    d, h = 0.01, 0.002
    grains = [(0.0, 0.0, 0.005 + 0.01 * k) for k in range(5)]
    phi = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    beads = [(0.012 * np.cos(p), 0.012 * np.sin(p), 0.02) for p in phi]
    return {"xyz": np.array(grains + beads), "radius": np.array([d / 2] * 5 + [h / 2] * 40),
            "type": np.array([1] * 5 + [2] * 40)}


def test_dump_written_for_ovito_reads_back(tmp_path):
    part = column()
    back = lammps_output.particles(lammps_output.read_dump(
        snapshots.write_dump(part, tmp_path / "c.dump")))
    np.testing.assert_allclose(back["xyz"], part["xyz"], rtol=1e-8)
    np.testing.assert_allclose(back["radius"], part["radius"])
    assert back["type"].tolist() == part["type"].tolist()


def test_matplotlib_renderer_draws_every_particle_at_its_size(tmp_path):
    fig, ax = plt.subplots()
    snapshots.render_matplotlib(column(), ax, (0.03, 0.0, 0.06))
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
    snapshots.render_ovito(column(), png, (0.03, 0.0, 0.06), (120, 120))
    img = mpimg.imread(png)[..., :3]
    red = (img[..., 0] > 0.45) & (img[..., 1] < 0.15) & (img[..., 2] < 0.15)
    sand = (img[..., 0] > 0.5) & (img[..., 1] > 0.35) & (img[..., 2] < 0.45) & ~red
    assert red.sum() > 20 and sand.sum() > 100

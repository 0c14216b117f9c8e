"""Small LAMMPS scenes that check the column's physics against known answers.

They reuse the column's own contact model (effects.contact.model); their scripts are
effects/probes.py:
- restitution: a grain hits the floor at v0 without gravity; e = -v_after/v0;
- hertz: two grains held at overlap delta; the normal force vs (4/3) E* sqrt(R*) delta^1.5;
- rolling: two grains held at an overlap and counter-spun (pure rolling, no slip): below
  the rolling cap the spring only oscillates (stable dt) or grows to the cap and chatters
  (dt above its critical step); above the cap both decelerate at mu_r F_n R* / I.
The loops are checked by the ring_compression scene against the elastica (ring_theory).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from . import effects as fx
from . import lammps_input, lammps_process, scene, timestep
from .effects import Block, Phase, compose, contact, gravity, loops
from .effects import probes as fx_probes
from .effects.contact import model as contact_model


def _grain_model(p: dict) -> str:
    E, _, K_r = scene.grain_stiffness(p)
    return contact_model(E, p["e_g"], p["nu_g"], p["mu"], K_r, p["gamma_r"],
                         p["mu"] * p["mu_r_ratio"])


def restitution(p: dict, v0: float, dt: float, workdir) -> float:
    """Measured coefficient of restitution of a grain-floor impact at speed v0."""
    script = fx_probes.restitution(_grain_model(p), p["d"], p["rho_g"], v0, dt)
    return lammps_process.run_script(script, workdir)["vz"] / v0


def hertz_force(p: dict, delta: float, workdir) -> float:
    """Normal force [N] between two grains at overlap delta (static, no damping)."""
    script = fx_probes.hertz(_grain_model(p), p["d"], p["rho_g"], delta)
    return lammps_process.run_script(script, workdir)["fx"]


def hertz_theory(p: dict, delta: float) -> float:
    E = p["E_g"] * p["E_g_scale"]
    E_star = E / (2 * (1 - p["nu_g"] ** 2))
    return 4 / 3 * E_star * math.sqrt(p["d"] / 4) * delta**1.5


def rolling_period(p: dict) -> float:
    """Period of the rolling spring on a grain pair: omega^2 = K_r R*^2 / (I/2), R* = d/4."""
    _, _, K_r = scene.grain_stiffness(p)
    m = p["rho_g"] * math.pi / 6 * p["d"] ** 3
    inertia = 0.1 * m * p["d"] ** 2
    return 2 * math.pi / math.sqrt(2 * K_r * (p["d"] / 4) ** 2 / inertia)


def rolling_cap_torque(p: dict, delta: float) -> float:
    """The rolling torque's Coulomb cap mu_r F_n R* at overlap delta [N m]."""
    return p["mu"] * p["mu_r_ratio"] * hertz_theory(p, delta) * p["d"] / 4


def rolling(p: dict, dt: float, workdir, delta: float = 1e-6, amplitude: float = 0.01,
            steps: int = 400) -> np.ndarray:
    """|omega_y| / omega0 of the spun grains over the second half of the run.

    omega0 is chosen so that the spring's linear amplitude is ``amplitude`` times the
    rolling displacement at the cap: a stable spring stays at <= 1; an unstable one grows
    to the cap, far above 1. With amplitude > 1 the spring saturates at once."""
    _, _, K_r = scene.grain_stiffness(p)
    omega_n = 2 * math.pi / rolling_period(p)
    cap = p["mu"] * p["mu_r_ratio"] * hertz_theory(p, delta) / K_r  # rolling displacement
    omega0 = amplitude * cap * omega_n / (2 * p["d"] / 4)
    script = fx_probes.rolling(_grain_model(p), p["d"], p["rho_g"], delta, omega0, dt, steps)
    lammps_process.run_script(script, workdir)
    return np.loadtxt(Path(workdir) / "omega.txt", comments="#", ndmin=2)[:, 1], omega0


def loop_pair(p: dict, mode: str, workdir, force: float = 1.0, t_run: float = 0.05
              ) -> float:
    """Two coaxial loops of the column's discretisation, one on the other; the lower one
    held, the upper one pushed down with ``force`` [N] in all (and, for mode "drag", spun
    about the axis by a tangential force of the same size, so that its beads slide over
    the lower loop's beads and gaps). In mode "press" the upper loop is turned by half a
    bead pitch: each of its beads sits over a gap, the easiest way through.

    Returns the vertical clearance [m] between the upper loop's lowest bead and the lower
    loop's highest after ``t_run`` at the column's dt: about h while the loops stay
    stacked, negative once the upper loop has passed through the lower one.
    """
    if mode not in ("press", "drag"):
        raise ValueError(f"mode = {mode!r}; allowed: press, drag")
    h = p["h"]
    lp = scene.build_loops(p, heights=np.array([0.0, h]))
    n = len(lp.positions) // 2
    if mode == "press":  # the upper loop turned by half a pitch
        pos = lp.positions.copy()
        phi = np.arctan2(pos[n:, 1], pos[n:, 0]) + math.pi / n
        pos[n:, 0], pos[n:, 1] = lp.ring_radius * np.cos(phi), lp.ring_radius * np.sin(phi)
        lp = dataclasses.replace(lp, positions=pos)
    base = scene.build("ring_compression", p)
    sc = dataclasses.replace(base, loops=lp)
    dt = timestep.choose(scene.build_column({**p, "S_i": max(p["S_i"], 2 * h / p["d"])}))["dt"]
    f = force / n
    # overdamped push: terminal speed 0.05 m/s under the per-bead force
    gamma = f / 0.05
    drive = [f"fix push up addforce 0.0 0.0 {-f:.9g}"]
    if mode == "drag":
        drive = ["variable ftx atom -" f"{f:.9g}*y/sqrt(x*x+y*y)",
                 "variable fty atom " f"{f:.9g}*x/sqrt(x*x+y*y)",
                 f"fix push up addforce v_ftx v_fty {-f:.9g}"]
    blocks = [contact.grain_contact(sc, beads=True), loops.stretching(lp),
              *([loops.bending(lp)] if lp.angle_b > 0 else []),
              loops.bead_motion(["push"]),
              Block("push", setup=("group low molecule 1", "group up molecule 2",
                                   "fix hold low setforce 0.0 0.0 0.0",
                                   f"fix damp up viscous {gamma:.9g}", *drive))]
    phases = [Phase("push", t_run)]
    script = compose(blocks, phases, dt, boundary="m m m", skin=0.1 * h,
                     every=fx.steps(0.01, dt), n_types=2, title="loop pair probe")
    script += 'print "RESULT gap $(bound(up,zmin)-bound(low,zmax):%.9g)"\n'
    data = lammps_input.data_file(sc, blocks)
    return lammps_process.run_script(script, workdir, files={"data.lmp": data}, timeout=1200)["gap"]


def loop_weight(p: dict, workdir) -> float:
    """The gravity force on one loop of the column's discretisation [N] (LAMMPS's sum of
    f_z over its beads, nothing else acting): the string's weight rho_l A L g whatever the
    beads' inertia scale, or the scaled beads would weigh bead_mass_scale times more."""
    lp = scene.build_loops(p, heights=np.array([0.0]))
    sc = dataclasses.replace(scene.build("ring_compression", p), loops=lp)
    blocks = [gravity.gravity(p["g"], p["bead_mass_scale"]), loops.stretching(lp),
              *([loops.bending(lp)] if lp.angle_b > 0 else []), loops.bead_motion(["weigh"])]
    script = compose(blocks, [Phase("weigh", 0.0)], 1e-7, boundary="m m m",
                     skin=0.1 * p["h"], every=1, n_types=2, title="loop weight probe")
    script += ("compute fzb beads reduce sum fz\nthermo_style custom step c_fzb\nrun 0\n"
               'print "RESULT fz $(c_fzb:%.12g)"\n')
    data = lammps_input.data_file(sc, blocks)
    return -lammps_process.run_script(script, workdir, files={"data.lmp": data})["fz"]

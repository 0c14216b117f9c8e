"""Scenes as pure data: grain start positions, loop beads, bonds, angles, materials.

Scenes (SCENES): ``column`` (the paper's column with flexible loops), ``rigid_rings``
(the same column with rigid acrylic-like rings), ``pedestal`` (the column on a pedestal
of its own diameter), ``pile`` (no loops: the grains collapse into a heap) and
``ring_compression`` (one loop, no grains) and ``pour`` (the grains alone, poured inside
the loops' inner radius and trimmed: the packing a column starts from when
``shared_pour`` is on), ``compression``, ``compression_rigid`` and ``compression_helix``
(the column, with strings, rigid rings or a helix, loaded by a plate once it stands),
``helix`` (the column wound in one continuous rod of pitch S_i, build_helix). Which
effects each simulates is decided in scenes.py.

Geometry (SI): the mold is a cylinder of inner radius R_mold on the floor z = 0. Loops
are rings of beads of diameter h whose centre line has radius R_mold - h/2 (they lie
against the mold wall, around the grains, as in the experiment), at heights
z = S, 2S, ... below H_i. Grains start on a jittered cubic lattice inside the loops
and are poured (fall and settle); grains whose top lies above H_i are then removed.

Loop discretisation: beads of diameter h at centre spacing r0 = bead_spacing*h. The
continuous ring's stretching rigidity EA = E_l*pi*h^2/4, bending rigidity EI = B*h
(the paper's B at r0 = h, Appendix B) and linear density rho_l*pi*h^2/4 are kept for
any r0: bond K = EA/(2 r0) (harmonic: U = K (r - r0)^2), angle coefficient
B_angle = EI / r0, bead mass = linear density * r0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .params import HELIX_SCENES, POURED_SCENES, SCENES

GRAIN, BEAD = 1, 2  # LAMMPS atom types of grains and loop beads


@dataclass(frozen=True)
class Loops:
    positions: np.ndarray  # (n, 3) bead centres
    loop_index: np.ndarray  # (n,) which loop (0 = lowest)
    bonds: np.ndarray  # (nb, 2) bead indices (0-based within beads)
    angles: np.ndarray  # (na, 3)
    heights: np.ndarray  # (n_loops,) initial loop heights [m]
    r0: float  # bead centre spacing [m]
    ring_radius: float  # loop centre-line radius [m]
    bond_k: float  # harmonic K [J m-2]
    angle_b: float  # cosine angle coefficient [J]
    bead_mass: float  # [kg]
    bead_density: float  # density giving bead_mass for a sphere of diameter h [kg m-3]
    true_bead_mass: float  # the loop's linear density times r0, bead_mass_scale not applied
    # the bond angle at rest [degree]: 180 (a straight string bent into a loop: angle_style
    # cosine) or a helix's own (stress-free as printed: cosine/shift, the same stiffness)
    angle_theta0: float = 180.0
    # torsion (a helix only): quadruplets of consecutive beads, their quadratic dihedral's
    # stiffness K [J rad-2] (E = K (phi - phi0)^2) and rest angle phi0 [degree]
    dihedrals: np.ndarray = field(default_factory=lambda: np.zeros((0, 4), int))
    dihedral_k: float = 0.0
    dihedral_phi0: float = 0.0


@dataclass(frozen=True)
class Scene:
    kind: str
    params: dict
    grains: np.ndarray  # (n, 3) initial grain centres
    loops: Loops
    grain_mass: float
    E_contact: float  # grain contact modulus after softening [Pa]
    K_t: float  # paper's tangential stiffness 4E/(2(2-nu)(1+nu)) [Pa]
    K_r: float  # rolling stiffness [N m-1]
    rigid_rings: bool = False
    extras: dict = field(default_factory=dict)

    @property
    def has_loops(self) -> bool:
        return len(self.loops.positions) > 0

    @property
    def has_grains(self) -> bool:
        return len(self.grains) > 0




def loop_heights(H_i: float, spacing: float) -> np.ndarray:
    """Loops at S, 2S, ... strictly below H_i: N_S = H_i/S spacings in the paper's sense."""
    n = int(math.floor(H_i / spacing - 1e-9))
    return spacing * np.arange(1, n + 1)


def build_loops(p: dict, heights: np.ndarray | None = None, rigid: bool = False) -> Loops:
    """Loops at ``heights`` (default: every S_i below H_i). Rigid rings keep their beads'
    real mass (the body, not a bead, is what moves) and carry no bonds or angles."""
    h, R = p["h"], p["R_mold"]
    ring_radius = R - h / 2
    circumference = 2 * math.pi * ring_radius
    n_per = max(8, int(round(circumference / (p["bead_spacing"] * h))))
    n_per += n_per % 2  # even: opposite beads exist (symmetric pinch, Appendix B)
    # Chord between neighbours on the ring = actual bond rest length.
    r0 = 2 * ring_radius * math.sin(math.pi / n_per)
    if heights is None:
        heights = loop_heights(p["H_i"], p["S_i"] * p["d"])
    phi = 2 * math.pi * np.arange(n_per) / n_per
    ring = np.column_stack([ring_radius * np.cos(phi), ring_radius * np.sin(phi)])
    pos, idx, bonds, angles = [], [], [], []
    for k, z in enumerate(heights):
        base = k * n_per
        pos.append(np.column_stack([ring, np.full(n_per, z)]))
        idx.append(np.full(n_per, k))
        i = np.arange(n_per)
        bonds.append(np.column_stack([base + i, base + (i + 1) % n_per]))
        angles.append(np.column_stack([base + (i - 1) % n_per, base + i, base + (i + 1) % n_per]))

    area = math.pi * h**2 / 4
    EA = p["E_l"] * area * p["bond_stiffness_scale"]
    EI = p["B"] * h
    true_bead_mass = p["rho_l"] * area * r0
    bead_mass = true_bead_mass * (1.0 if rigid else p["bead_mass_scale"])
    bead_volume = math.pi / 6 * h**3
    empty = np.zeros((0, 3))
    return Loops(
        positions=np.vstack(pos) if pos else empty,
        loop_index=np.concatenate(idx) if idx else np.zeros(0, int),
        bonds=np.vstack(bonds) if bonds and not rigid else np.zeros((0, 2), int),
        angles=np.vstack(angles) if angles and not rigid else np.zeros((0, 3), int),
        heights=heights,
        r0=r0,
        ring_radius=ring_radius,
        bond_k=0.0 if rigid else EA / (2 * r0),
        angle_b=0.0 if rigid else EI / r0,
        bead_mass=bead_mass,
        bead_density=bead_mass / bead_volume,
        true_bead_mass=true_bead_mass,
    )


def build_helix(p: dict) -> Loops:
    """One continuous rod wound as a helix of pitch S_i d around the column (the paper's
    Fig. 5c), from the floor (centre line at h/2) up to H_i - h/2, on the loops' radius
    R_mold - h/2, with the loops' beads, stretching and bending (the same EA, EI and linear
    density as build_loops at the same bead count a turn): bonds between consecutive beads,
    angles at every inner bead, free ends. A printed helix is stress-free in its own shape,
    so its angles rest at the helix's bond angle (angle_theta0; a loop's rest straight) with
    the loops' bending stiffness, and its dihedrals at the helix's own with the rod's
    torsional stiffness GJ = EI/(1 + nu_l). Without torsion an open rod's bending plane
    turns freely from bead to bead: the helix could then open (bulge) at no cost in
    bending and let the grains out, which a closed loop cannot do (its length bounds what
    it encloses). The torsion also gives the helix its axial (spring) stiffness. Each turn
    is a molecule of its own (loop_index, counted from the bottom), so turns collide as
    loops do and the release of the top turns (uncoil_turns) removes whole molecules; a
    turn's beads are consecutive.
    At zero pitch one turn is build_loops' ring, open at one bond."""
    h, R = p["h"], p["R_mold"]
    ring = build_loops(p, heights=np.zeros(1))
    n_per = len(ring.positions)
    rise = p["S_i"] * p["d"]
    z0, z1 = h / 2, p["H_i"] - h / 2
    n = int(math.floor((z1 - z0) / rise * n_per)) + 1
    k = np.arange(n)
    phi = 2 * math.pi * k / n_per
    radius = R - h / 2
    pos = np.column_stack([radius * np.cos(phi), radius * np.sin(phi), z0 + rise * k / n_per])
    # the chord between neighbours, with the rise: the bonds' rest length
    r0 = math.hypot(2 * radius * math.sin(math.pi / n_per), rise / n_per)
    area = math.pi * h**2 / 4
    EA = p["E_l"] * area * p["bond_stiffness_scale"]
    true_bead_mass = p["rho_l"] * area * r0
    bead_mass = true_bead_mass * p["bead_mass_scale"]
    b1, b2, b3 = pos[1] - pos[0], pos[2] - pos[1], pos[3] - pos[2]
    theta0 = math.degrees(math.acos(float(np.dot(-b1, b2) / (np.linalg.norm(b1)
                                                             * np.linalg.norm(b2)))))
    # torsion GJ = E_l J / (2 (1 + nu_l)) with J = 2 I: EI / (1 + nu_l), on the dihedral of
    # each four consecutive beads (phi changes by r0 times the centre line's torsion),
    # scaled by the numerics' torsion_stiffness_scale
    GJ = p["B"] * h / (1 + p["nu_l"])
    return Loops(
        positions=pos, loop_index=k // n_per,
        bonds=np.column_stack([k[:-1], k[1:]]),
        angles=np.column_stack([k[:-2], k[1:-1], k[2:]]),
        heights=z0 + rise * (np.arange(int(k[-1] // n_per) + 1) + 0.5),
        r0=r0, ring_radius=radius, bond_k=EA / (2 * r0), angle_b=p["B"] * h / r0,
        bead_mass=bead_mass, bead_density=bead_mass / (math.pi / 6 * h**3),
        true_bead_mass=true_bead_mass, angle_theta0=theta0,
        dihedrals=np.column_stack([k[:-3], k[1:-2], k[2:-1], k[3:]]),
        dihedral_k=GJ / (2 * r0) * p["torsion_stiffness_scale"],
        dihedral_phi0=dihedral_angle(b1, b2, b3))


def dihedral_angle(b1: np.ndarray, b2: np.ndarray, b3: np.ndarray) -> float:
    """The dihedral angle [degree] of three consecutive bond vectors (IUPAC: cis 0,
    right-handed positive), as LAMMPS's dihedral styles measure it."""
    n1, n2 = np.cross(b1, b2), np.cross(b2, b3)
    return math.degrees(math.atan2(float(np.linalg.norm(b2) * np.dot(b1, n2)),
                                   float(np.dot(n1, n2))))


def helix_turns(lp: Loops) -> int:
    """The turns (molecules) of a helix, the top one possibly partial."""
    return int(lp.loop_index.max()) + 1 if len(lp.loop_index) else 0


def grains_needed(p: dict, packing: float = 0.58) -> int:
    """Grains that fill the mold to H_i at a random packing (wall effects ignored)."""
    vol = math.pi * (p["R_mold"] - p["h"]) ** 2 * p["H_i"]
    return int(math.ceil(packing * vol / (math.pi / 6 * p["d"] ** 3)))


def grain_lattice(p: dict, n: int, rng: np.random.Generator, inner: float | None = None
                  ) -> np.ndarray:
    """n grains on a jittered cubic lattice inside the loops, from the floor upwards.

    Spacing 1.1 d with jitter below 0.05 d keeps every pair apart; the layer
    sites are rotated per layer and shuffled, so the packing after the pour is random
    and reproducible from the seed.
    """
    d = p["d"]
    a = 1.1 * d
    inner = p["R_mold"] - p["h"] if inner is None else inner  # the wall the grains fill
    r_max = inner - 0.55 * d
    m = int(math.ceil(r_max / a))
    gx, gy = np.meshgrid(np.arange(-m, m + 1) * a, np.arange(-m, m + 1) * a)
    site = np.column_stack([gx.ravel(), gy.ravel()])
    site = site[np.hypot(site[:, 0], site[:, 1]) <= r_max - 0.05 * d]
    if len(site) == 0:
        raise ValueError("mold too narrow for one grain")
    out = []
    z = 0.5 * d + 0.06 * d
    while sum(len(o) for o in out) < n:
        th = rng.uniform(0, 2 * math.pi)
        rot = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
        layer = site @ rot.T
        layer = layer[np.hypot(layer[:, 0], layer[:, 1]) <= r_max - 0.05 * d]
        jit = rng.uniform(-0.045 * d, 0.045 * d, size=(len(layer), 3))
        out.append(np.column_stack([layer, np.full(len(layer), z)]) + jit)
        z += a
    allp = np.vstack(out)
    return allp[:n]


def grain_stiffness(p: dict) -> tuple[float, float, float]:
    """Contact modulus after softening, the paper's K_t = 4E/(2(2-nu)(1+nu)), and K_r
    (k_r_ratio K_t, times the numerics' rolling_stiffness_scale)."""
    E = p["E_g"] * p["E_g_scale"]
    nu = p["nu_g"]
    K_t = 4 * E / (2 * (2 - nu) * (1 + nu))
    return E, K_t, p["k_r_ratio"] * K_t * p["rolling_stiffness_scale"]


def no_loops() -> Loops:
    z = np.zeros((0, 3))
    return Loops(z, np.zeros(0, int), np.zeros((0, 2), int), np.zeros((0, 3), int),
                 np.zeros(0), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Packing:
    """A settled, trimmed pour: grain centres, velocities and angular velocities (SI)."""

    positions: np.ndarray  # (n, 3)
    velocities: np.ndarray  # (n, 3)
    omegas: np.ndarray  # (n, 3)
    n_poured: int  # grains poured before the trim


def build(kind: str, p: dict, packing: Packing | None = None) -> Scene:
    """A scene of ``kind`` (one of SCENES) from validated parameters (params.validate).

    With ``packing`` (a pour's result) the grains start there, at the pour's velocities,
    instead of on the lattice: the scene then skips its own pour and trim."""
    if kind not in SCENES:
        raise ValueError(f"scene = {kind!r} is unknown; allowed: {list(SCENES)}")
    E, K_t, K_r = grain_stiffness(p)
    rigid = kind in ("rigid_rings", "compression_rigid")
    extras: dict = {}
    if kind == "ring_compression":
        grains = np.zeros((0, 3))
        loops = build_loops(p, heights=np.zeros(1))
    elif packing is not None:
        if kind not in POURED_SCENES:
            raise ValueError(f"scene {kind!r} cannot start from a shared pour")
        grains = np.asarray(packing.positions, float)
        loops = build_helix(p) if kind in HELIX_SCENES else build_loops(p, rigid=rigid)
        extras = {"packing": packing}
    else:
        rng = np.random.default_rng(p["seed"])
        n = int(math.ceil(grains_needed(p) * p["fill_overfill"]))
        grains = grain_lattice(p, n, rng, inner=p["R_mold"] - (0 if kind == "pile" else p["h"]))
        loops = (no_loops() if kind in ("pile", "pour") else build_helix(p)
                 if kind in HELIX_SCENES else build_loops(p, rigid=rigid))
    return Scene(kind=kind, params=dict(p), grains=grains, loops=loops,
                 grain_mass=p["rho_g"] * math.pi / 6 * p["d"] ** 3, E_contact=E, K_t=K_t,
                 K_r=K_r, rigid_rings=rigid, extras=extras)


def build_column(p: dict) -> Scene:
    """The paper's column scene from validated parameters (see params.validate)."""
    return build("column", p)

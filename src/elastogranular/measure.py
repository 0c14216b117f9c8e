"""Measurements on particle data. Pure functions of positions.

Column height H (the paper's H_i and H_f): the highest grain top, z + d/2, among the
grains whose centre lies on the column's footprint, i.e. at a radial distance
r <= R_mold from the mold axis. Grains that escaped into the pile around the column
lie outside the footprint and do not count; a fully collapsed column leaves a heap
whose apex is on the footprint, so H_f is then the heap's apex height. The same
definition gives H_i after the fill is trimmed and has settled inside the mold.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from .scene import BEAD, GRAIN


def footprint_mask(xyz: np.ndarray, R: float) -> np.ndarray:
    return np.hypot(xyz[:, 0], xyz[:, 1]) <= R


def column_height(grains_xyz: np.ndarray, d: float, R: float) -> float:
    on = footprint_mask(grains_xyz, R)
    if not on.any():
        return 0.0
    return float(grains_xyz[on, 2].max() + d / 2)


def loop_heights(bead_xyz: np.ndarray, loop: np.ndarray) -> np.ndarray:
    """Mean height of each loop's beads, ordered by loop index."""
    ids = np.unique(loop)
    return np.array([bead_xyz[loop == k, 2].mean() for k in ids])


def max_overlap(xyz: np.ndarray, radius: np.ndarray) -> float:
    """Largest overlap (r_i + r_j - |x_i - x_j|) of any contact, in metres (0 if none)."""
    if len(xyz) < 2:
        return 0.0
    pairs = cKDTree(xyz).query_pairs(2 * radius.max(), output_type="ndarray")
    if len(pairs) == 0:
        return 0.0
    dist = np.linalg.norm(xyz[pairs[:, 0]] - xyz[pairs[:, 1]], axis=1)
    ov = radius[pairs[:, 0]] + radius[pairs[:, 1]] - dist
    return float(max(ov.max(), 0.0))


def surface_profile(grains_xyz: np.ndarray, d: float, n_sectors: int = 8, width: float = 0.5
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Heap surface: (bin centres r, surface height) in radial bins of ``width`` d.

    The surface in a bin is the highest grain top (z + d/2) in each of ``n_sectors``
    angular sectors, median over the sectors that hold grains (so one stray grain does not
    make a surface).
    """
    if len(grains_xyz) == 0:
        return np.zeros(0), np.zeros(0)
    w = width * d
    r = np.hypot(grains_xyz[:, 0], grains_xyz[:, 1])
    phi = np.arctan2(grains_xyz[:, 1], grains_xyz[:, 0])
    top = grains_xyz[:, 2] + d / 2
    rb = (r // w).astype(int)
    sb = ((phi + np.pi) / (2 * np.pi) * n_sectors).astype(int) % n_sectors
    nb = rb.max() + 1
    surf = np.full((nb, n_sectors), np.nan)
    np.fmax.at(surf, (rb, sb), top)
    prof = np.array([np.median(row[np.isfinite(row)]) if np.isfinite(row).any() else np.nan
                     for row in surf])
    return (np.arange(nb) + 0.5) * w, prof


def repose_angle(grains_xyz: np.ndarray, d: float, lo: float = 1.5, hi: float = 0.8
                 ) -> dict:
    """Angle of repose of a heap: the surface slope where it is a slope.

    A straight line is fitted to the surface profile (surface_profile) on the flank: from
    the apex outwards, the contiguous bins whose height lies between ``lo`` d (above the
    single layer of grains at the toe) and ``hi`` times the apex height (below the rounded
    apex). Returns alpha [rad], its standard error, the apex height and the number of bins
    fitted (alpha is NaN with fewer than 4: a heap too flat or too small to have a flank).
    """
    r, s = surface_profile(grains_xyz, d)
    ok = np.isfinite(s)
    out = {"alpha": np.nan, "alpha_sigma": np.nan, "apex": float(np.nanmax(s)) if ok.any()
           else 0.0, "n_bins": 0}
    if not ok.any():
        return out
    i_apex = int(np.nanargmax(s))
    idx = []
    for i in range(i_apex, len(s)):
        if not ok[i] or s[i] < lo * d:
            break
        if s[i] <= hi * out["apex"]:
            idx.append(i)
    out["n_bins"] = len(idx)
    if len(idx) < 4:
        return out
    (slope, _), cov = np.polyfit(r[idx], s[idx], 1, cov=True)
    out["alpha"] = float(np.arctan(-slope))
    out["alpha_sigma"] = float(np.sqrt(cov[0, 0]) / (1 + slope**2))
    return out


def loop_sector_heights(bead_xyz: np.ndarray, loop: np.ndarray, n_sectors: int = 8
                        ) -> np.ndarray:
    """Each loop's local height in ``n_sectors`` equal angular sectors around the column
    axis: the mean height of its beads in the sector, (n_loops, n_sectors), loops in loop-id
    order (NaN where a loop has no bead in a sector)."""
    phi = np.arctan2(bead_xyz[:, 1], bead_xyz[:, 0])
    sb = ((phi + np.pi) / (2 * np.pi) * n_sectors).astype(int) % n_sectors
    out = np.full((len(np.unique(loop)), n_sectors), np.nan)
    for i, k in enumerate(np.unique(loop)):
        for j in range(n_sectors):
            m = (loop == k) & (sb == j)
            if m.any():
                out[i, j] = bead_xyz[m, 2].mean()
    return out


def final_spacings(sector_z: np.ndarray, ground: float | None = 0.0) -> np.ndarray:
    """Local spacings of the loops still on the column, azimuth by azimuth: (n, n_sectors),
    NaN-padded.

    ``sector_z``: loop_sector_heights. Loops whose mean height is below the column's foot
    (z < 0: fallen off the pedestal) are left out. In each sector the loops' local heights
    are ordered and each spacing is the difference between neighbours there (tilted or
    crossed loops are neighbours where they are, not by their mean heights), as the paper
    measures S_f "at multiple points around the circumference". With ``ground`` (the
    pedestal's top) the lowest loop's height above it is the first spacing: "a string will
    fall until the spacing between it and the string below it (or the ground) is ... S_c".
    """
    z = np.asarray(sector_z, float)
    if len(z):
        z = z[np.nanmean(z, axis=1) >= 0]
    n_sec = z.shape[1] if z.ndim == 2 else 0
    cols = []
    for j in range(n_sec):
        zj = np.sort(z[np.isfinite(z[:, j]), j])
        if ground is not None and len(zj):
            zj = np.concatenate([[ground], zj])
        cols.append(np.diff(zj))
    n = max((len(c) for c in cols), default=0)
    out = np.full((n, n_sec), np.nan)
    for j, c in enumerate(cols):
        out[:len(c), j] = c
    return out


def loop_spacings(bead_xyz: np.ndarray, loop: np.ndarray, n_sectors: int = 8) -> np.ndarray:
    """Local spacings between adjacent loops (final_spacings without the ground), in
    ``n_sectors`` angular sectors, flattened, sectors without beads left out."""
    s = final_spacings(loop_sector_heights(bead_xyz, loop, n_sectors), ground=None).ravel()
    return s[np.isfinite(s)]


def loop_bending(bead_xyz: np.ndarray, loop: np.ndarray) -> dict[str, np.ndarray]:
    """Out-of-plane bending of each loop: amplitude and dominant wavelength along the ring.

    A loop's mean plane is the least-squares plane z = a + b x + c y through its beads
    (this removes the loop's height and tilt, which are not bending); its bending amplitude
    y~ is the largest |z - plane| of its beads (a grain bends a loop locally, so the peak is
    what the model's y~ describes). The deviation, ordered by angle around the ring, is
    Fourier-analysed: the dominant mode m >= 2 (modes 0 and 1 are height and tilt) gives
    the bending wavelength 2 pi r / m, r the loop's mean radius. y_local is the same peak
    after the modes m <= 2 are removed too (the global saddle), i.e. bending on scales
    shorter than half the ring. Returns arrays per loop (ordered by mean height): z_mean,
    y_tilde, y_local, mode, wavelength, radius, and the profiles (angle, deviation) as lists.
    """
    out = {k: [] for k in ("z_mean", "y_tilde", "y_local", "mode", "wavelength", "radius",
                           "phi", "dev")}
    for k in np.unique(loop):
        p = bead_xyz[loop == k]
        A = np.column_stack([np.ones(len(p)), p[:, 0], p[:, 1]])
        coef, *_ = np.linalg.lstsq(A, p[:, 2], rcond=None)
        dev = p[:, 2] - A @ coef
        phi = np.mod(np.arctan2(p[:, 1] - p[:, 1].mean(), p[:, 0] - p[:, 0].mean()), 2 * np.pi)
        o = np.argsort(phi)
        coef_f = np.fft.rfft(dev[o])
        spec = np.abs(coef_f)
        m = int(np.argmax(spec[2:]) + 2) if len(spec) > 2 else 0
        coef_f[:3] = 0  # beads are evenly spaced along the ring: modes by index
        local = np.fft.irfft(coef_f, n=len(o))
        r = float(np.hypot(p[:, 0] - p[:, 0].mean(), p[:, 1] - p[:, 1].mean()).mean())
        out["z_mean"].append(float(p[:, 2].mean()))
        out["y_tilde"].append(float(np.abs(dev).max()))
        out["y_local"].append(float(np.abs(local).max()))
        out["mode"].append(m)
        out["wavelength"].append(2 * np.pi * r / m if m else np.nan)
        out["radius"].append(r)
        out["phi"].append(phi[o])
        out["dev"].append(dev[o])
    order = np.argsort(out["z_mean"])
    return {k: ([v[i] for i in order] if k in ("phi", "dev") else np.asarray(v)[order])
            for k, v in out.items()}


def loglog_slope(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Least-squares slope of log y against log x and its standard error (NaN if < 4)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    if ok.sum() < 4 or len(np.unique(x[ok])) < 2:
        return np.nan, np.nan
    (s, _), cov = np.polyfit(np.log(x[ok]), np.log(y[ok]), 1, cov=True)
    return float(s), float(np.sqrt(cov[0, 0]))


def grain_scene(kind: str, p: dict, grain_mass: float, rigid_rings: bool, initial: dict,
                final: dict, removed: int = 0, loop_com: tuple | None = None
                ) -> tuple[dict, dict]:
    """What a run of a grain scene measured: (scalars, arrays for the record).

    ``initial`` and ``final`` are particle sets (lammps_output.particles plus, for the
    final state, velocities ``v`` and angular velocities ``omega``, (n, 3) each);
    ``removed``: grains deliberately deleted (fallen off a pedestal), not lost;
    ``loop_com``: (steps, heights (n_t, n_loops)) of the loops' centres of mass.
    """
    d, R = p["d"], p["R_mold"]
    gi = initial["type"] == GRAIN
    gf = final["type"] == GRAIN
    bead = final["type"] == BEAD
    H_i = column_height(initial["xyz"][gi], d, R)
    H_f = column_height(final["xyz"][gf], d, R)
    v, om = final["v"][gf], final["omega"]
    # translation + rotation (solid sphere: I = m d^2 / 10)
    ke = 0.5 * grain_mass * (v**2).sum(1) + 0.5 * 0.1 * grain_mass * d**2 * (om[gf] ** 2).sum(1)
    grains_f = final["xyz"][gf]
    res = {
        "H_i": H_i,
        "H_f": H_f,
        "H_f_over_H_i": H_f / H_i if H_i > 0 else np.nan,
        "n_grains": int(gi.sum()),
        "n_remaining": int(footprint_mask(grains_f, R).sum()),
        "max_overlap_over_d": max_overlap(grains_f, np.full(len(grains_f), d / 2)) / d,
        "final_ke_per_grain": float(ke.mean()) if len(ke) else 0.0,
        "max_bead_omega": float(np.abs(om[bead]).max()) if bead.any() and not rigid_rings
        else 0.0,
        "n_removed": int(removed),
        "lost_atoms": int(len(initial["type"]) - len(final["type"]) - removed),
    }
    arrays = {}
    if bead.any():
        arrays["loop_height_final"] = ("loop", loop_heights(final["xyz"][bead],
                                                            final["mol"][bead]))
    if kind == "pile":
        rep = repose_angle(grains_f, d)
        res.update({"repose_angle": math.degrees(rep["alpha"]),
                    "repose_angle_sigma": math.degrees(rep["alpha_sigma"]),
                    "heap_apex": rep["apex"], "repose_bins": rep["n_bins"]})
        r, s = surface_profile(grains_f, d)
        arrays["surface_height"] = ("r", s, r)
    if kind == "pedestal":
        sp = loop_spacings(final["xyz"][bead], final["mol"][bead])
        res.update({"spacing_mean": float(sp.mean()) if len(sp) else np.nan,
                    "spacing_median": float(np.median(sp)) if len(sp) else np.nan,
                    "n_spacings": len(sp)})
    if kind in ("pedestal", "helix") and loop_com is not None and len(loop_com[0]):
        t, z = loop_com
        # a helix's turns: all of them, released or not (its final loops are those left)
        arrays["loop_com_z"] = (("loop_time", "turn" if kind == "helix" else "loop"), z, t)
    return res, arrays


def packing(p: dict, grain_mass: float, xyz: np.ndarray, v: np.ndarray, omega: np.ndarray
            ) -> dict:
    """A pour's packing after the trim: its fill height (H_i before the loops are placed),
    grains kept, their mean kinetic energy and largest overlap."""
    d = p["d"]
    ke = 0.5 * grain_mass * (v**2).sum(1) + 0.05 * grain_mass * d**2 * (omega**2).sum(1)
    return {"H_i": column_height(xyz, d, p["R_mold"]), "n_grains": len(xyz),
            "final_ke_per_grain": float(ke.mean()) if len(ke) else 0.0,
            "max_overlap_over_d": max_overlap(xyz, np.full(len(xyz), d / 2)) / d,
            "lost_atoms": 0}


def ring(p: dict, ring_radius: float, loads: dict) -> tuple[dict, dict]:
    """Ring compression: loaded-diameter shortening per load level and the ring's constants.

    ``loads``: lammps_output.read_loads (F, D per level, bead KE, unloaded D0)."""
    D0 = loads["D0"]
    res = {"ring_radius": ring_radius, "circumference": 2 * math.pi * ring_radius,
           "EI": p["B"] * p["h"], "D0": D0, "final_ke_ring": float(loads["ke"][-1]),
           "max_Delta": float((D0 - loads["D"]).max())}
    return res, {"F": ("load", loads["F"]), "Delta": ("load", D0 - loads["D"])}


# Failure modes of a compressed column (compression): what ended its load-bearing.
SLIP_BOUND = 0.5  # [d] a loop that moved this far from the affine compression slid
ESCAPE_FRACTION = 0.01  # grains off the footprint (of those on it at load start): squeezed out
PEAK_DROP = 0.05  # the stress stayed this far below its peak: the column yielded
PEAK_WINDOW = 0.01  # ... over the last this much strain (one slip does not make a peak)
FAILURE_MODES = ("bound reached", "loops slide", "grains squeeze out", "yield")


def peak_state(strain: np.ndarray, stress: np.ndarray) -> tuple[int, bool]:
    """(index of the peak stress, whether the column still bore it at the end): held if
    the stress came back within PEAK_DROP of its peak in the last PEAK_WINDOW of strain
    (then the peak is only a lower bound on what the column bears)."""
    strain, stress = np.asarray(strain, float), np.asarray(stress, float)
    k = int(np.nanargmax(stress))
    end = strain >= strain[-1] - PEAK_WINDOW
    return k, bool(np.nanmax(stress[end]) >= (1 - PEAK_DROP) * stress[k])


def failure_mode(held: bool, slip_over_d: float, escaped: int, n_start: float) -> str:
    """What ended a column's load-bearing: the run's bound, a loop that slid SLIP_BOUND d
    off the affine compression, ESCAPE_FRACTION of the grains off the footprint, or
    neither (the packing yielded in place)."""
    if held:
        return "bound reached"
    if slip_over_d > SLIP_BOUND:
        return "loops slide"
    if escaped >= max(1, ESCAPE_FRACTION * n_start):
        return "grains squeeze out"
    return "yield"


def loop_tensions(bead_xyz: np.ndarray, loop: np.ndarray, r0: float, EA: float) -> np.ndarray:
    """Each loop's mean tension [N] from its beads' positions: EA (r - r0)/r0 averaged over
    its bonds (beads in ring order, as the scene builds them; ordered by loop id)."""
    out = []
    for k in np.unique(loop):
        p = bead_xyz[loop == k]
        r = np.linalg.norm(p - np.roll(p, -1, axis=0), axis=1)
        out.append(EA * float(np.mean(r - r0)) / r0)
    return np.asarray(out)


def compression(p: dict, series: dict, settled: dict, final: dict, r0: float, EA: float,
                rigid: bool, n_turns: int = 0) -> tuple[dict, dict]:
    """A compressed column: stress-strain curve, peak, failure mode, loop tensions.

    ``series``: plate.txt (time, z_plate, F_plate, F_floor, bond_strain, n_footprint, H_c);
    ``settled``, ``final``: particle sets (lammps_output.particles) of the standing column
    and of the compressed one; ``r0``, ``EA``: the bonds' rest length and stiffness as
    simulated. Stress = F_plate / (pi R_mold^2), strain = (H_c - z_plate) / H_c with H_c
    the column's height (its top grain) when the plate set off (negative before the plate
    reaches the grains: it may meet a loop lying on them first). The peak is a lower bound
    ("bound reached") when the column still bore it at the end (peak_state). A helix
    (``n_turns`` > 0: its turns are the molecules, its beads need their atom ids) is an
    open rod: its tensions are its turns' (helix_turns), with no bond closing a turn."""
    d, R = p["d"], p["R_mold"]
    t = np.asarray(series["time"], float)
    if len(t) < 2:
        raise ValueError("plate.txt holds fewer than two rows: the plate never moved")
    H_c = float(series["H_c"][0])
    area = math.pi * R**2
    stress = np.asarray(series["F_plate"], float) / area
    strain = (H_c - np.asarray(series["z_plate"], float)) / H_c
    k, held = peak_state(strain, stress)
    peak = float(stress[k])
    bead_s, bead_f = settled["type"] == BEAD, final["type"] == BEAD
    n_fp = np.asarray(series["n_footprint"], float)
    escaped = int(n_fp[0] - n_fp.min())
    slip = 0.0
    if bead_s.any() and bead_f.any():
        z0 = loop_heights(settled["xyz"][bead_s], settled["mol"][bead_s])
        z1 = loop_heights(final["xyz"][bead_f], final["mol"][bead_f])
        if len(z0) == len(z1):
            slip = float(np.abs(z1 - z0 * (1 - strain[-1])).max() / d)
    mode = failure_mode(held, slip, escaped, n_fp[0])
    # weight carried by the floor before the plate touched: the standing column's own
    F_floor = np.asarray(series["F_floor"], float)
    res = {"H_c": H_c, "peak_stress": peak, "strain_at_peak": float(strain[k]),
           "peak_is_bound": int(held), "final_strain": float(strain[-1]),
           "grains_escaped": escaped, "max_loop_slip_over_d": slip,
           "floor_force_start": float(F_floor[0]),
           "inertial_number_peak": inertial_number(p, H_c, peak),
           "inertial_number_weight": inertial_number(p, H_c, 0.6 * p["rho_g"] * p["g"] * H_c),
           "plate_froude": p["plate_speed"] / math.sqrt(p["g"] * d)}
    arrays = {"plate_stress": ("plate_time", stress, t), "plate_strain": ("plate_time", strain),
              "floor_force": ("plate_time", F_floor),
              "plate_n_footprint": ("plate_time", n_fp)}
    if not rigid and bead_f.any():
        bs = np.asarray(series["bond_strain"], float)
        res["max_bond_strain_load"] = float(bs.max())
        res["max_bond_tension"] = float(EA * bs.max())
        if n_turns:
            _, ten = helix_turns(final["id"][bead_f], final["mol"][bead_f],
                                 final["xyz"][bead_f], r0, EA, n_turns)
        else:
            ten = loop_tensions(final["xyz"][bead_f], final["mol"][bead_f], r0, EA)
        res["max_loop_tension_final"] = float(np.nanmax(ten))
        arrays["loop_tension_final"] = ("loop", ten)
    return {**res, "failure_mode": FAILURE_MODES.index(mode)}, arrays


def inertial_number(p: dict, H: float, stress: float) -> float:
    """I = (plate_speed / H) d sqrt(rho_g / stress): the plate's strain rate against the
    grains' rearrangement rate at that stress. Quasi-static below about 1e-3."""
    if stress <= 0:
        return math.inf
    return p["plate_speed"] / H * p["d"] * math.sqrt(p["rho_g"] / stress)


def helix_turns(ids: np.ndarray, mol: np.ndarray, xyz: np.ndarray, r0: float, EA: float,
                n_turns: int) -> tuple[np.ndarray, np.ndarray]:
    """Each turn's mean height [m] and mean tension [N] from a helix's beads (atom ids,
    molecule ids 1..n_turns, positions): a bond joins consecutive ids, its tension is
    EA (r - r0)/r0, and a turn holds the bonds that start on its beads. Turns with no bead
    (released) read NaN."""
    order = np.argsort(ids)
    ids, mol, xyz = ids[order], mol[order].astype(int), xyz[order]
    z, ten = np.full(n_turns, np.nan), np.full(n_turns, np.nan)
    bonded = np.diff(ids) == 1
    r = np.linalg.norm(np.diff(xyz, axis=0), axis=1)
    t_bond = EA * (r - r0) / r0
    for m in range(1, n_turns + 1):
        on = mol == m
        if on.any():
            z[m - 1] = xyz[on, 2].mean()
        b = on[:-1] & bonded
        if b.any():
            ten[m - 1] = t_bond[b].mean()
    return z, ten

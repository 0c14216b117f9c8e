"""The run record: one netCDF file per run with parameters, measurements and provenance.

Layout of ``record.nc``:
- scalar variables H_i, H_f, H_f_over_H_i, n_grains, n_remaining, wall_time, ... with
  units and long names;
- time series along ``time`` (column top H_top, grains on the footprint, mean grain
  kinetic energy, largest bond strain);
- final loop heights along ``loop``;
- the final particles along ``particle`` (positions, radii, types, loop ids), and, when
  the run dumped a trajectory, its frames along ``frame``: figures and side studies read
  these, never the run's working files;
- attributes: every parameter (``param_<name>``), numerics and provenance (LAMMPS
  version, dt and what limited it, steps, simulated time, ranks, package version/commit),
  health, and ``status`` ("ok" or "failed: <why>").

The file is written to a temporary name and renamed into place, so an interrupted
write never leaves a record; a record with status other than "ok" carries NaN heights.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import xarray as xr

from . import cf

SCALARS = {
    "H_i": ("m", "initial column height (settled fill, highest grain top on the footprint)"),
    "H_f": ("m", "final column height (highest grain top on the footprint)"),
    "H_f_over_H_i": ("1", "final over initial column height"),
    "n_grains": ("1", "grains in the column after trimming to H_i"),
    "n_remaining": ("1", "grains on the footprint at the end"),
    "n_loops": ("1", "number of loops"),
    "n_beads": ("1", "loop beads"),
    "n_poured": ("1", "grains poured before trimming to H_i"),
    "N_S": ("1", "number of loop spacings H_i / S_i"),
    "wall_time": ("s", "wall-clock time of the LAMMPS run"),
    "core_seconds": ("s", "wall time x MPI ranks x threads"),
    "cpu_seconds": ("s", "CPU time (user + system) of the LAMMPS processes: what the run "
                    "cost, whatever else the machine ran"),
    "steps": ("1", "timesteps run"),
    "simulated_time": ("s", "simulated time"),
    "dt": ("s", "timestep"),
    "lost_atoms": ("1", "atoms lost from the simulation"),
    "max_overlap_over_d": ("1", "largest grain-grain overlap at the end / d"),
    "max_bond_strain": ("1", "largest |r - r0|/r0 of any loop bond over the run"),
    "max_overlap_over_d_run": ("1", "largest grain-grain overlap / d over the run"),
    "final_ke_per_grain": ("J", "mean grain kinetic energy at the end"),
    "max_bead_omega": ("rad s-1", "largest loop-bead angular velocity (beads do not spin)"),
    "fate_stopped": ("1", "1: the run stopped once its fate was decided (fate_stop): its "
                     "heights are upper bounds of where it would have come to rest"),
    "pour_steps": ("1", "timesteps of the shared pour this run started from (NaN: poured "
                   "inline; a shared pour's steps count once per pour)"),
    "pour_wall_time": ("s", "wall-clock time of that pour"),
    "pour_cpu_seconds": ("s", "CPU time of that pour's LAMMPS processes"),
}
# Written only by the scenes that measure them.
SCENE_SCALARS = {
    "n_removed": ("1", "grains removed after falling off the pedestal"),
    "repose_angle": ("degree", "angle of repose of the heap (surface slope fit)"),
    "repose_angle_sigma": ("degree", "standard error of the repose-angle fit"),
    "heap_apex": ("m", "heap apex height"),
    "repose_bins": ("1", "radial bins in the repose-angle fit"),
    "spacing_mean": ("m", "mean final local spacing between adjacent loops"),
    "spacing_median": ("m", "median final local spacing between adjacent loops"),
    "n_spacings": ("1", "local loop spacings measured (adjacent loops x sectors)"),
    "ring_radius": ("m", "ring centre-line radius R"),
    "circumference": ("m", "ring circumference l = 2 pi R"),
    "EI": ("N m2", "ring bending rigidity EI = B h"),
    "D0": ("m", "unloaded diameter between the loaded beads"),
    "final_ke_ring": ("J", "ring kinetic energy at the end of the last load level"),
    "max_Delta": ("m", "largest loaded-diameter shortening"),
    "H_c": ("m", "compression: column top when the plate set off (strain reference)"),
    "peak_stress": ("Pa", "compression: largest plate stress (force / pi R_mold^2); a lower "
                    "bound when peak_is_bound"),
    "strain_at_peak": ("1", "compression: plate strain at the peak stress"),
    "peak_is_bound": ("1", "compression: 1 if the stress was still within 5 % of its peak at "
                      "the end (the column held to the run's limit)"),
    "final_strain": ("1", "compression: plate strain at the end"),
    "failure_mode": ("1", "compression: 0 bound reached, 1 loops slide, 2 grains squeeze out, "
                     "3 yield (measure.FAILURE_MODES)"),
    "grains_escaped": ("1", "compression: grains that left the footprint under the plate"),
    "max_loop_slip_over_d": ("1", "compression: largest loop displacement from the affine "
                             "compression / d"),
    "floor_force_start": ("N", "compression: the floor's force when the plate set off (the "
                          "column's weight)"),
    "inertial_number_peak": ("1", "compression: (v/H_c) d sqrt(rho_g/stress) at the peak"),
    "inertial_number_weight": ("1", "compression: the same at the column's own weight stress "
                               "0.6 rho_g g H_c (the largest that matters)"),
    "plate_froude": ("1", "compression: plate_speed / sqrt(g d)"),
    "max_bond_strain_load": ("1", "compression: largest bond strain while loaded"),
    "max_bond_tension": ("N", "compression: largest bond tension, EA x that strain (EA as "
                         "simulated)"),
    "max_loop_tension_final": ("N", "compression: largest mean loop tension at the end"),
    "n_turns": ("1", "helix: its turns (the top one possibly partial)"),
    "pitch": ("m", "helix: the rise of one turn (S_i d)"),
    "H_settled": ("m", "helix uncoiling: the column top once it stood, before the first "
                  "release"),
    "H_settled_over_H_i": ("1", "helix uncoiling: H_settled / H_i"),
    "turns_released": ("1", "helix uncoiling: turns released, top first"),
}
ARRAYS = {
    "loop_height_final": ("m", "final mean loop height"),
    "surface_height": ("m", "heap surface height (median over sectors of the top grain)"),
    "loop_com_z": ("m", "loop centre-of-mass height"),
    "F": ("N", "applied point force (each of the two opposite loads)"),
    "Delta": ("m", "shortening of the loaded diameter"),
    "final_position": ("m", "position of every particle at the end (x, y, z)"),
    "particle_radius": ("m", "particle radius"),
    "particle_type": ("1", "particle type: 1 grain, 2 loop bead"),
    "particle_loop": ("1", "loop of a bead (1, 2, ...; 0 for grains)"),
    "final_velocity": ("m s-1", "velocity of every grain at the end (pour records)"),
    "final_omega": ("rad s-1", "angular velocity of every grain at the end (pour records)"),
    "traj_position": ("m", "particle positions per trajectory frame (NaN past its count)"),
    "traj_radius": ("m", "particle radii per trajectory frame"),
    "traj_type": ("1", "particle types per trajectory frame (0 past its count)"),
    "plate_stress": ("Pa", "plate stress: force / pi R_mold^2"),
    "plate_strain": ("1", "plate strain: (H_c - z_plate) / H_c"),
    "floor_force": ("N", "force the floor carries"),
    "plate_n_footprint": ("1", "grains on the footprint under the plate"),
    "loop_tension_final": ("N", "mean tension of each loop at the end (EA as simulated)"),
    "release_turn_z": ("m", "helix uncoiling: each turn's mean height as each release began "
                       "(NaN: released)"),
    "release_turn_tension": ("N", "helix uncoiling: each turn's mean bond tension as each "
                             "release began (EA as simulated; NaN: released)"),
}
COORDS = {
    "r": ("m", "radial distance from the mold axis (bin centre)"),
    "loop_time": ("s", "simulated time of the loop heights"),
    "frame": ("s", "simulated time of the trajectory frame"),
    "plate_time": ("s", "simulated time of the plate's record"),
}
# What a scene's run must measure (finite) to count as ok.
REQUIRED = {
    "column": ("H_i", "final_ke_per_grain", "max_overlap_over_d", "H_f", "H_f_over_H_i"),
    "rigid_rings": ("H_i", "final_ke_per_grain", "max_overlap_over_d", "H_f", "H_f_over_H_i"),
    "pedestal": ("H_i", "final_ke_per_grain", "H_f", "H_f_over_H_i"),  # loops may all fall
    "helix": ("H_i", "final_ke_per_grain", "max_overlap_over_d", "H_f", "H_f_over_H_i"),
    "pile": ("H_i", "final_ke_per_grain", "H_f", "heap_apex"),  # alpha may be NaN: too flat
    "ring_compression": ("D0", "max_Delta"),
    "pour": ("H_i", "n_grains", "final_ke_per_grain"),
    "compression": ("H_i", "H_f", "H_f_over_H_i", "peak_stress"),
    "compression_rigid": ("H_i", "H_f", "H_f_over_H_i", "peak_stress"),
    "compression_helix": ("H_i", "H_f", "H_f_over_H_i", "peak_stress"),
}
SERIES = {
    "H_top": ("m", "column top on the footprint"),
    "n_footprint": ("1", "grains on the footprint"),
    "ke_per_grain": ("J", "mean grain kinetic energy"),
    "bond_strain": ("1", "largest loop bond strain"),
    "overlap_over_d": ("1", "largest grain-grain overlap / d"),
    "grains_removed": ("1", "grains removed so far after falling off the pedestal"),
    "D_loaded": ("m", "distance between the two loaded beads"),
    "z_mold": ("m", "height of the lifted mold's rim above the floor"),
}


def _attr(v):
    if isinstance(v, bool):
        return int(v)
    if isinstance(v, (dict, list, tuple)):
        return json.dumps(v)
    if v is None:
        return ""
    return v


def build(params: dict, scalars: dict, series: dict | None, arrays: dict, attrs: dict
          ) -> xr.Dataset:
    """``arrays``: name -> (dims, values[, coordinate values]) for names in ARRAYS."""
    ds = xr.Dataset()
    for k, (units, long) in SCALARS.items():
        ds[k] = xr.DataArray(float(scalars.get(k, np.nan)), attrs={"units": units,
                                                                    "long_name": long})
    for k, (units, long) in SCENE_SCALARS.items():
        if k in scalars:
            ds[k] = xr.DataArray(float(scalars[k]), attrs={"units": units, "long_name": long})
    if series is not None and len(series.get("time", [])):
        t = np.asarray(series["time"], float)
        ds = ds.assign_coords(time=("time", t, {"units": "s", "long_name": "simulated time"}))
        for k, (units, long) in SERIES.items():
            if k in series:
                ds[k] = ("time", np.asarray(series[k], float), {"units": units,
                                                                "long_name": long})
    for k, (dims, vals, *coord) in arrays.items():
        dims = (dims,) if isinstance(dims, str) else tuple(dims)
        vals = np.asarray(vals, float)
        if coord:
            cu, cl = COORDS[dims[0]]
            ds = ds.assign_coords({dims[0]: (dims[0], np.asarray(coord[0], float),
                                             {"units": cu, "long_name": cl})})
        units, long = ARRAYS[k]
        ds[k] = (dims, vals, {"units": units, "long_name": long})
    for k, v in params.items():
        ds.attrs[f"param_{k}"] = _attr(v)
    for k, v in attrs.items():
        ds.attrs[k] = _attr(v)
    return ds


def write(ds: xr.Dataset, path: str | os.PathLike) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".partial")
    cf.stamp(ds, path).to_netcdf(tmp, engine="netcdf4")
    os.replace(tmp, path)
    return path


def read(path: str | os.PathLike) -> xr.Dataset:
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return ds.load()


def params_of(ds: xr.Dataset) -> dict:
    return {k[len("param_"):]: v for k, v in ds.attrs.items() if k.startswith("param_")}

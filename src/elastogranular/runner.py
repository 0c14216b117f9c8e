"""Run one scene in LAMMPS and write its run record. The only module that starts processes.

The runner writes the scene's input (lammps_input), launches LAMMPS (streaming progress,
enforcing the timeout), hands what LAMMPS wrote to lammps_output and measure, and writes
the record (record.py). It parses and measures nothing itself.

LAMMPS comes from the PyPI wheel (``lammps[mpi]``); its binary links mpich's
``libmpi.so.12``, which the ``mpich`` wheel installs outside the loader's path, so the
runner locates it through the installed package metadata and sets LD_LIBRARY_PATH for
the child process only. Several MPI ranks use the same wheel's ``mpirun``.
"""

from __future__ import annotations

import hashlib
import math
import os
import shutil
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np

from . import (
    __version__,
    identity,
    lammps_input,
    lammps_process,
    measure,
    params,
    provenance,
    record,
    scene,
    scenes,
    timestep,
)
from . import lammps_output as out_
from .lammps_process import RunFailed


def run_column(values: dict, out_dir: str | os.PathLike, **kw) -> Path:
    """The main scene: see run_scene."""
    return run_scene(values, out_dir, scene_kind="column", **kw)


def load_pour(path: str | os.PathLike, p: dict) -> tuple[scene.Packing, dict]:
    """The packing of a pour record, checked against the run that starts from it: every
    POUR_KEYS value must match (else ParameterError), and the pour must have succeeded
    (else RunFailed naming its status)."""
    ds = record.read(path)
    if ds.attrs.get("scene") != "pour":
        raise params.ParameterError(f"{path} is not a pour record (scene "
                                    f"{ds.attrs.get('scene')!r})")
    have = {**params.POUR_KEYS_ADDED, **record.params_of(ds)}
    diff = [k for k in params.POUR_KEYS if not _same(have.get(k), p[k])]
    if diff:
        raise params.ParameterError(
            f"the pour {path} was made with other values of {diff} "
            f"({', '.join(f'{k}: {have.get(k)!r} vs {p[k]!r}' for k in diff)})")
    status = ds.attrs.get("status", "unknown")
    info = {"pour_run_id": ds.attrs.get("run_id", ""), "pour_record": str(path),
            "pour_status": status}
    if status != "ok":
        raise RunFailed(f"its pour {ds.attrs.get('run_id', path)} {status}")
    pk = scene.Packing(positions=ds["final_position"].values,
                       velocities=ds["final_velocity"].values,
                       omegas=ds["final_omega"].values, n_poured=int(ds["n_poured"]))
    info.update(packing_sha256=packing_hash(pk.positions), pour_steps=int(ds["steps"]),
                pour_wall_time=float(ds["wall_time"]),
                pour_cpu_seconds=float(ds["cpu_seconds"]) if "cpu_seconds" in ds else np.nan)
    return pk, info


def _same(a, b) -> bool:
    if isinstance(b, bool) or isinstance(a, bool):
        return int(bool(a)) == int(bool(b))
    try:
        return float(a) == float(b)
    except (TypeError, ValueError):
        return a == b


def packing_hash(positions: np.ndarray) -> str:
    """SHA-256 of the grain positions' float64 bytes: equal hashes, identical packings."""
    return hashlib.sha256(np.ascontiguousarray(positions, dtype="<f8").tobytes()).hexdigest()


def _lammps(work: Path, out: Path, ranks: int, threads: int, t_total: float,
            timeout: float | None, label: str, progress: Callable[[str], None]):
    """Run LAMMPS on ``work/in.lmp`` (its log to ``out/lammps.log``): (return code, error
    text, wall s, CPU s, each phase's start time)."""
    cmd, env = lammps_process.lammps_command(ranks)
    cmd = cmd + ["-in", "in.lmp", "-log", "none", "-nocite"]
    env["OMP_NUM_THREADS"] = str(threads)
    if threads > 1:
        cmd += ["-sf", "omp", "-pk", "omp", str(threads)]
    starts: dict[str, float] = {}
    rc, err, wall, cpu = lammps_process.execute(cmd, env, work, out / "lammps.log", progress,
                                                t_total, timeout, label, starts)
    return rc, err, wall, cpu, starts


def run_scene(values: dict, out_dir: str | os.PathLike, scene_kind: str = "column",
              ranks: int = 1, threads: int = 1, timeout: float | None = None,
              progress: Callable[[str], None] | None = None, keep_files: bool = True,
              everything: bool = False, preset: str = "standard",
              pour: str | os.PathLike | None = None, run_id: str | None = None,
              validated: bool = False) -> Path:
    """Validate, build, simulate, measure; write ``out_dir/record.nc``. Returns its path.

    Parameter or timestep errors raise before LAMMPS starts. A LAMMPS failure writes a
    record with status 'failed: ...' and NaN results; an interrupt or timeout writes none.
    ``everything`` switches every effect on (the all-on baseline; benchmarks only; it
    pours inline); ``preset`` names the numerics preset ``values`` were resolved with (the
    run id's hash is relative to it, identity.run_id). With ``shared_pour`` on, a column,
    rigid-ring or pedestal run starts from the pour record ``pour`` (its POUR_KEYS must
    match), or, without one, pours first into ``out_dir/pour``. ``validated``: ``values``
    are a state point's parameters, resolved and validated by the planner (used as they
    are, with its ``run_id``).
    """
    progress = progress or (lambda s: print(s, file=sys.stderr, flush=True))
    p = (dict(values) if validated
         else params.for_scene(params.validate(values, scene_kind), scene_kind))
    if run_id is None:
        run_id = (identity.pour_id(p) if scene_kind == "pour"
                  else identity.run_id(scene_kind, p, preset))
    out = Path(out_dir)
    got = _start_from_pour(p, scene_kind, preset, run_id, out, pour, everything, ranks,
                           threads, timeout, progress, keep_files)
    if isinstance(got, Path):
        return got  # its pour failed: the record says so
    packing, pour_info = got
    sc = scene.build(scene_kind, p, packing=packing)
    ts = timestep.choose(sc)
    dt = ts["dt"]
    out.mkdir(parents=True, exist_ok=True)
    rec_path = out / "record.nc"
    if rec_path.exists():
        rec_path.unlink()  # a stale record must not survive a rerun that fails
    work = out / "lammps"
    effect_names, t_total = _write_input(sc, dt, everything, work)
    label = run_id
    progress(f"[{scene_kind} {label}] dt = {dt:.3g} s (limited by {ts['limited_by']}), "
             f"{len(sc.grains)} grains, {len(sc.loops.positions)} loop beads, "
             f"{len(sc.loops.heights)} loops, ranks {ranks}, threads {threads}; effects: "
             f"{' '.join(effect_names)}")
    rc, err, wall, cpu, starts = _lammps(work, out, ranks, threads, t_total, timeout,
                                         f"{scene_kind} {label}", progress)
    log_text = (out / "lammps.log").read_text()
    steps = out_.log_steps(log_text)
    series = out_.read_series(work / "timeseries.txt")
    attrs = _record_attrs(label, scene_kind, preset, log_text, ranks, threads, ts, sc,
                          effect_names, everything, starts, pour_info)
    scal = _run_scalars(p, sc, scene_kind, dt, wall, cpu, steps, ranks, threads, packing,
                        pour_info, series)
    scal["fate_stopped"] = float(any(ln == "FATE decided" for ln in log_text.splitlines()))
    status, arrays = _measured(sc, scene_kind, work, dt, series, rc, err, scal)
    attrs["status"] = status
    ds = record.build(p, scal, series, arrays, attrs)
    if not keep_files:
        shutil.rmtree(work, ignore_errors=True)
    else:
        (work / "data.lmp").unlink(missing_ok=True)  # large and rebuilt from the parameters
    key = record.REQUIRED[scene_kind][-1]
    progress(f"[{scene_kind} {label}] {status}: {key} = {scal.get(key, np.nan):.4g}, "
             f"{steps} steps in {wall:.1f} s wall")
    return record.write(ds, rec_path)


def _write_input(sc, dt: float, everything: bool, work: Path) -> tuple[list[str], float]:
    """A fresh LAMMPS folder with the scene's data file and script: (effects, total time)."""
    if work.exists():
        shutil.rmtree(work)
    work.mkdir()
    data, script, effect_names, t_total = lammps_input.build(sc, dt, everything)
    (work / "data.lmp").write_text(data)
    (work / "in.lmp").write_text(script)
    return effect_names, t_total


def _measured(sc, scene_kind: str, work: Path, dt: float, series: dict, rc: int, err: str,
              scal: dict) -> tuple[str, dict]:
    """(status, arrays) of a finished LAMMPS run, its measurements added to ``scal``; a run
    that failed, or measured a required value as non-finite, is 'failed: why', with NaN."""
    try:
        last = "packing.dump" if scene_kind == "pour" else "final.dump"
        if rc != 0 or not (work / last).exists():
            raise RunFailed(out_.explain(err, dt) or f"LAMMPS exited with code {rc}")
        res, arrays = _measure(sc, work, dt, series)
        scal.update(res)
        for k in record.REQUIRED[scene_kind]:
            if not math.isfinite(scal[k]):
                raise RunFailed(f"non-finite {k} at the end of the run")
    except RunFailed as exc:
        for k in record.REQUIRED[scene_kind]:
            scal[k] = np.nan
        return f"failed: {exc}", {}
    return "ok", arrays


def _start_from_pour(p, scene_kind, preset, run_id, out, pour, everything, ranks, threads,
                     timeout, progress, keep_files):
    """(packing, pour_info) a run starts from: the shared pour's packing (pouring it first
    into ``out/pour`` when no record is given), or none (inline); or, when the pour
    failed, the failed record written for this run."""
    packing, pour_info = None, {}
    if params.uses_shared_pour(p, scene_kind) and not everything:
        if pour is None:
            pour = run_scene(params.pour_values(p), out / "pour", scene_kind="pour",
                             ranks=ranks, threads=threads, timeout=timeout,
                             progress=progress, keep_files=keep_files)
            pour_info["pour_protocol"] = "own"
        try:
            packing, more = load_pour(pour, p)
            pour_info.update(more)
        except RunFailed as exc:
            return _failed_before_start(p, scene_kind, preset, run_id, out, str(exc),
                                        progress, {**pour_info, "pour_record": str(pour)})
        pour_info.setdefault("pour_protocol", "shared")
    else:
        pour_info["pour_protocol"] = "inline" if scene_kind in params.POURED_SCENES else ""
    return packing, pour_info


def _record_attrs(label, scene_kind, preset, log_text, ranks, threads, ts, sc, effect_names,
                  everything, starts, pour_info) -> dict:
    """A run record's attributes: its identity, provenance, timestep and loop numerics."""
    attrs = {
        "run_id": label,
        "scene": scene_kind,
        "preset": preset,
        "package_version": __version__,
        **provenance.attrs(),
        "lammps_date": out_.log_date(log_text),
        "ranks": ranks,
        "threads": threads,
        "dt_auto": ts["dt_auto"],
        "dt_limited_by": ts["limited_by"],
        "dt_candidates": ts["candidates"],
        "dt_critical_steps": ts["critical_steps"],
        "dt_override": ts["override"],
        "bead_rest_length": sc.loops.r0,
        "bond_k": sc.loops.bond_k,
        "angle_b": sc.loops.angle_b,
        "bead_mass": sc.loops.bead_mass,
        "K_t": sc.K_t,
        "K_r": sc.K_r,
        "beads_spin": 0,
        "effects": effect_names,
        "all_effects_on": int(everything),
        "phase_start_times": starts,  # simulated time [s] at which each phase began
        **{k: v for k, v in pour_info.items()
           if k not in ("pour_steps", "pour_wall_time", "pour_cpu_seconds")},
    }
    return attrs


def _run_scalars(p, sc, scene_kind, dt, wall, cpu, steps, ranks, threads, packing, pour_info,
                 series) -> dict:
    """A run record's cost and size scalars, and what its time series say."""
    scal = {"dt": dt, "wall_time": wall, "core_seconds": wall * ranks * threads,
            "cpu_seconds": cpu,
            "steps": steps, "n_loops": len(sc.loops.heights),
            "n_beads": len(sc.loops.positions),
            "n_poured": packing.n_poured if packing is not None else len(sc.grains),
            "pour_steps": pour_info.get("pour_steps", np.nan),
            "pour_wall_time": pour_info.get("pour_wall_time", np.nan),
            "pour_cpu_seconds": pour_info.get("pour_cpu_seconds", np.nan)}
    if sc.has_loops and scene_kind != "ring_compression":
        scal["N_S"] = p["H_i"] / (p["S_i"] * p["d"])
    if len(series["time"]):
        scal["simulated_time"] = series["time"][-1]
        if "bond_strain" in series:
            scal["max_bond_strain"] = float(np.nanmax(series["bond_strain"]))
        if "overlap_over_d" in series:
            scal["max_overlap_over_d_run"] = float(np.nanmax(series["overlap_over_d"]))
    return scal


def _measure(sc: scene.Scene, work: Path, dt: float, series: dict) -> tuple[dict, dict]:
    """Read what LAMMPS wrote and measure it: (scalars, arrays) for the record, including
    the final particles (and the trajectory, if one was dumped) so that figures and side
    studies read the record, never the run's working files. A pour keeps its packing at
    full precision with velocities (what the runs that start from it read)."""
    if sc.kind == "pour":
        cols = out_.read_dump(work / "packing.dump")
        xyz = np.column_stack([cols["x"], cols["y"], cols["z"]])
        v = np.column_stack([cols["vx"], cols["vy"], cols["vz"]])
        om = np.column_stack([cols["omegax"], cols["omegay"], cols["omegaz"]])
        res = measure.packing(sc.params, sc.grain_mass, xyz, v, om)
        return res, {"final_position": (("particle", "xyz"), xyz),
                     "final_velocity": (("particle", "xyz"), v),
                     "final_omega": (("particle", "xyz"), om),
                     "particle_radius": ("particle", cols["radius"]),
                     "particle_type": ("particle", np.full(len(xyz), scene.GRAIN))}
    fin_cols = out_.read_dump(work / "final.dump")
    fin = out_.particles(fin_cols)
    arrays = {"final_position": (("particle", "xyz"), fin["xyz"]),
              "particle_radius": ("particle", fin["radius"]),
              "particle_type": ("particle", fin["type"]),
              "particle_loop": ("particle", fin["mol"])}
    if (work / "traj.dump").exists():
        t, tr = out_.read_trajectory(work / "traj.dump", dt)
        arrays.update({f"traj_{k}": (dims, v, t) for k, (dims, v) in tr.items()})
    if sc.kind == "ring_compression":
        res, more = measure.ring(sc.params, sc.loops.ring_radius,
                                 out_.read_loads(work / "loads.txt", work / "d0.txt"))
        return res, {**arrays, **more}
    fin["v"] = np.column_stack([fin_cols["vx"], fin_cols["vy"], fin_cols["vz"]])
    fin["omega"] = np.column_stack([fin_cols["omegax"], fin_cols["omegay"], fin_cols["omegaz"]])
    gone = series.get("grains_removed", [])
    t, z = out_.read_loop_com(work / "loops.txt")
    initial = out_.particles(out_.read_dump(work / "initial.dump"))
    if sc.kind in params.COMPRESSION_SCENES:
        return _measure_compression(sc, work, initial, fin, arrays)
    res, more = measure.grain_scene(
        sc.kind, sc.params, sc.grain_mass, sc.rigid_rings, initial, fin,
        removed=int(gone[-1]) if len(gone) else 0, loop_com=(t * dt, z))
    if sc.kind == "helix":
        hres, hmore = _measure_helix(sc, work, res["H_i"])
        res.update(hres)
        more.update(hmore)
    return res, {**arrays, **more}


def _measure_helix(sc: scene.Scene, work: Path, H_i: float) -> tuple[dict, dict]:
    """A helix's turns, and for an uncoiling (scenes.helix_releases) the standing column
    before it (settled.dump) and every turn's height and tension as each release began
    (release<j>.dump)."""
    lp = sc.loops
    n = scene.helix_turns(lp)
    res = {"n_turns": n, "pitch": sc.params["S_i"] * sc.params["d"]}
    rel = scenes.helix_releases(sc)
    if not rel:
        return res, {}
    if not (work / "settled.dump").exists():
        raise RunFailed("no settled.dump: the run ended before the uncoiling began")
    settled = out_.particles(out_.read_dump(work / "settled.dump"))
    g = settled["type"] == scene.GRAIN
    res["H_settled"] = measure.column_height(settled["xyz"][g], sc.params["d"],
                                             sc.params["R_mold"])
    res["H_settled_over_H_i"] = res["H_settled"] / H_i
    EA = 2 * lp.bond_k * lp.r0
    zs, ts = [], []
    for j in range(len(rel)):
        cols = out_.read_dump(work / f"release{j}.dump")
        z, ten = measure.helix_turns(np.asarray(cols["id"]).astype(int),
                                     np.asarray(cols["mol"]), np.column_stack(
                                         [cols["x"], cols["y"], cols["z"]]), lp.r0, EA, n)
        zs.append(z)
        ts.append(ten)
    res["turns_released"] = len(rel)
    return res, {"release_turn_z": (("release", "turn"), np.array(zs)),
                 "release_turn_tension": (("release", "turn"), np.array(ts))}


def _with_motion(cols: dict) -> dict:
    pt = out_.particles(cols)
    pt["v"] = np.column_stack([cols["vx"], cols["vy"], cols["vz"]])
    pt["omega"] = np.column_stack([cols["omegax"], cols["omegay"], cols["omegaz"]])
    return pt


def _measure_compression(sc: scene.Scene, work: Path, initial: dict, fin: dict, arrays: dict
                         ) -> tuple[dict, dict]:
    """The standing column (settled.dump) measured as a column's end, then its compression
    (plate.txt and final.dump)."""
    if not (work / "settled.dump").exists():
        raise RunFailed("no settled.dump: the run ended before the plate set off")
    settled = _with_motion(out_.read_dump(work / "settled.dump"))
    res, more = measure.grain_scene("column", sc.params, sc.grain_mass, sc.rigid_rings,
                                    initial, settled)
    lp = sc.loops
    try:
        helix = sc.kind in params.HELIX_SCENES
        cres, cmore = measure.compression(sc.params, out_.read_series(work / "plate.txt"),
                                          settled, fin, lp.r0, 2 * lp.bond_k * lp.r0,
                                          sc.rigid_rings,
                                          scene.helix_turns(lp) if helix else 0)
    except ValueError as exc:
        raise RunFailed(str(exc)) from None
    res["lost_atoms"] = int(len(initial["type"]) - len(fin["type"]))
    if helix:
        res.update(_measure_helix(sc, work, res["H_i"])[0])
    return {**res, **cres}, {**arrays, **more, **cmore}


def _failed_before_start(p: dict, kind: str, preset: str, label: str, out: Path, why: str,
                         progress: Callable[[str], None], extra: dict) -> Path:
    """A run that cannot start (its pour failed): a record saying so, NaN results."""
    scal = {k: np.nan for k in record.REQUIRED[kind]}
    attrs = {"run_id": label, "scene": kind, "preset": preset, "package_version": __version__,
             **provenance.attrs(), **extra, "status": f"failed: {why}"}
    progress(f"[{kind} {label}] failed: {why}")
    return record.write(record.build(p, scal, None, {}, attrs), out / "record.nc")



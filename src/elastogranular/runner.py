"""Run one column in LAMMPS and write its run record. The only module that starts processes.

LAMMPS comes from the PyPI wheel (``lammps[mpi]``); its binary links mpich's
``libmpi.so.12``, which the ``mpich`` wheel installs outside the loader's path, so the
runner locates it through the installed package metadata and sets LD_LIBRARY_PATH for
the child process only. Several MPI ranks use the same wheel's ``mpirun``.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from importlib import metadata
from pathlib import Path

import numpy as np

from . import __version__, lammps_input, measure, params, record, scene, timestep
from .effects import grains as fx_grains
from .effects import loops as fx_loops


class RunFailed(RuntimeError):
    pass


def _locate(dist: str, pattern: str) -> Path | None:
    try:
        files = metadata.files(dist) or []
    except metadata.PackageNotFoundError:
        return None
    for f in files:
        if re.search(pattern, str(f)):
            return Path(f.locate()).resolve()
    return None


def lammps_command(ranks: int = 1) -> tuple[list[str], dict[str, str]]:
    """The command prefix that starts LAMMPS on ``ranks`` MPI ranks, and its environment."""
    lmp = _locate("lammps", r"lammps/lmp$")
    if lmp is None:
        raise RunFailed("LAMMPS binary not found: install the 'lammps[mpi]' wheel")
    env = dict(os.environ)
    libmpi = _locate("mpich", r"libmpi\.so\.12$")
    if libmpi is not None:
        env["LD_LIBRARY_PATH"] = os.pathsep.join(
            x for x in (str(libmpi.parent), env.get("LD_LIBRARY_PATH", "")) if x)
    if ranks <= 1:
        return [str(lmp)], env
    mpirun = _locate("mpich", r"bin/mpirun$") or shutil.which("mpirun")
    if mpirun is None:
        raise RunFailed("mpirun not found: install the 'mpich' wheel (lammps[mpi])")
    return [str(mpirun), "-np", str(ranks), str(lmp)], env


def lammps_module(*cmdargs: str):
    """A ``lammps.lammps`` instance from the PyPI wheel, for scripting from Python.

    The wheel's liblammps.so needs mpich's libmpi.so.12, which lives outside the loader's
    search path; loading it globally first (by path, from the mpich wheel's metadata)
    lets ``import lammps`` work without any LD_LIBRARY_PATH export.
    """
    import ctypes

    libmpi = _locate("mpich", r"libmpi\.so\.12$")
    if libmpi is not None:
        ctypes.CDLL(str(libmpi), mode=ctypes.RTLD_GLOBAL)
    import lammps

    return lammps.lammps(cmdargs=list(cmdargs) or ["-screen", "none", "-log", "none", "-nocite"])


def lammps_version() -> str:
    try:
        return metadata.version("lammps")
    except metadata.PackageNotFoundError:
        return "unknown"


def git_commit() -> str:
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "-C", str(here), "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True, timeout=5)
        return out.stdout.strip() if out.returncode == 0 else ""
    except (OSError, subprocess.SubprocessError):
        return ""


def _read_series(path: Path) -> dict[str, np.ndarray]:
    """The time series a scene's effects print (columns named by the file's title line)."""
    if not path.exists():
        return {"time": np.zeros(0)}
    lines = path.read_text().splitlines()
    names = lines[0].lstrip("#").split() if lines else ["time"]
    rows = []
    for line in lines[1:]:
        parts = line.split()
        if len(parts) != len(names):
            continue
        try:
            rows.append([float(x) for x in parts])
        except ValueError:
            continue
    arr = np.array(rows) if rows else np.zeros((0, len(names)))
    return {n: arr[:, i] for i, n in enumerate(names)}


def _execute(cmd, env, cwd: Path, log: Path, progress: Callable[[str], None], t_total: float,
             timeout: float | None, label: str, starts: dict | None = None
             ) -> tuple[int, str, float]:
    """Run LAMMPS, stream progress, return (exit code, last error text, wall seconds).
    ``starts`` (if given) receives each phase's simulated start time."""
    t0 = time.perf_counter()
    err = ""
    phase = "start"
    last_report = 0.0
    t_sim_last = 0.0
    with open(log, "w") as logf:
        with subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True,
                              start_new_session=True) as proc:
            try:
                assert proc.stdout is not None
                for line in proc.stdout:
                    logf.write(line)
                    s = line.strip()
                    if s.startswith("PHASE "):
                        phase = s.split()[1]
                        if starts is not None:
                            starts[phase] = t_sim_last
                        progress(f"[{label}] phase {phase} at simulated {t_sim_last:.3f} s of "
                                 f"at most {t_total:.3f} s, wall {time.perf_counter() - t0:.0f} s")
                    elif s.startswith("ERROR") or "ERROR on proc" in s:
                        err = s
                    else:
                        now = time.perf_counter()
                        t_sim = _thermo_time(s)
                        t_sim_last = t_sim if t_sim is not None else t_sim_last
                        if t_sim is not None and now - last_report > 5:
                            last_report = now
                            progress(f"[{label}] {phase}: simulated {t_sim:.3f} s of at most "
                                     f"{t_total:.3f} s, wall {now - t0:.0f} s")
                    if timeout and time.perf_counter() - t0 > timeout:
                        _kill(proc)
                        raise RunFailed(f"timeout after {timeout:.0f} s wall in phase {phase}")
                rc = proc.wait()
            except BaseException:
                _kill(proc)
                raise
    return rc, err, time.perf_counter() - t0


HEALTH = {
    "health_nan": "NaN in energies, bond lengths or column height",
    "health_ke": "mean grain kinetic energy above the largest starting potential energy",
    "health_strain": f"loop bond strain above {fx_loops.STRAIN_BOUND:g}",
    "health_overlap": f"grain overlap above {fx_grains.OVERLAP_BOUND:g} d",
}


BLOWUP = ("Too many neighbor bins", "Out of range atoms", "missing on proc", "Lost atoms",
          "Non-numeric", "nan")


def _explain(err: str, dt: float) -> str:
    """Prefix LAMMPS's halt message with what the breached health check means."""
    m = re.search(r"fix-id (health_\w+) met on step (\d+) with value (\S+)", err)
    if not m:
        if any(x in err for x in BLOWUP):
            return f"numerical blow-up between health checks (atoms flew apart): {err}"
        return err
    step = int(m.group(2))
    return (f"health check {m.group(1)} ({HEALTH.get(m.group(1), '')}) breached at step "
            f"{step} (t = {step * dt:.4g} s), value {m.group(3)}")


def _thermo_time(line: str) -> float | None:
    """Simulated time from a thermo line (step time atoms cpu), else None."""
    tok = line.split()
    if len(tok) != 4 or not tok[0].isdigit():
        return None
    try:
        return float(tok[1])
    except ValueError:
        return None


def _kill(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()


def run_column(values: dict, out_dir: str | os.PathLike, **kw) -> Path:
    """The main scene: see run_scene."""
    return run_scene(values, out_dir, scene_kind="column", **kw)


def run_scene(values: dict, out_dir: str | os.PathLike, scene_kind: str = "column",
              ranks: int = 1, threads: int = 1, timeout: float | None = None,
              progress: Callable[[str], None] | None = None, keep_files: bool = True,
              everything: bool = False) -> Path:
    """Validate, build, simulate, measure; write ``out_dir/record.nc``. Returns its path.

    Parameter or timestep errors raise before LAMMPS starts. A LAMMPS failure writes a
    record with status 'failed: ...' and NaN results; an interrupt or timeout writes none.
    ``everything`` switches every effect on (the all-on baseline; benchmarks only).
    """
    progress = progress or (lambda s: print(s, file=sys.stderr, flush=True))
    p = params.validate(values, scene_kind)
    sc = scene.build(scene_kind, p)
    ts = timestep.choose(sc)
    dt = ts["dt"]
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rec_path = out / "record.nc"
    if rec_path.exists():
        rec_path.unlink()  # a stale record must not survive a rerun that fails
    work = out / "lammps"
    if work.exists():
        shutil.rmtree(work)
    work.mkdir()
    data, script, effect_names, t_total = lammps_input.build(sc, dt, everything)
    (work / "data.lmp").write_text(data)
    (work / "in.lmp").write_text(script)
    label = params.scene_run_id(scene_kind, p["mu"], p["B"], p["S_i"], p["seed"])
    progress(f"[{scene_kind} {label}] dt = {dt:.3g} s (limited by {ts['limited_by']}), "
             f"{len(sc.grains)} grains, {len(sc.loops.positions)} loop beads, "
             f"{len(sc.loops.heights)} loops, ranks {ranks}, threads {threads}; effects: "
             f"{' '.join(effect_names)}")
    cmd, env = lammps_command(ranks)
    cmd = cmd + ["-in", "in.lmp", "-log", "none", "-nocite"]
    env["OMP_NUM_THREADS"] = str(threads)
    if threads > 1:
        cmd += ["-sf", "omp", "-pk", "omp", str(threads)]
    starts: dict[str, float] = {}
    rc, err, wall = _execute(cmd, env, work, out / "lammps.log", progress, t_total, timeout,
                             f"{scene_kind} {label}", starts)
    log_text = (out / "lammps.log").read_text()
    steps = sum(int(m) for m in re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps",
                                           log_text))
    series = _read_series(work / "timeseries.txt")
    attrs = {
        "run_id": label,
        "scene": scene_kind,
        "package_version": __version__,
        "git_commit": git_commit(),
        "lammps_version": lammps_version(),
        "lammps_date": (re.search(r"LAMMPS \(([^)]*)\)", log_text) or [None, ""])[1],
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
    }
    scal = {"dt": dt, "wall_time": wall, "core_seconds": wall * ranks * threads,
            "steps": steps, "n_loops": len(sc.loops.heights),
            "n_beads": len(sc.loops.positions), "n_poured": len(sc.grains)}
    if sc.has_loops and scene_kind != "ring_compression":
        scal["N_S"] = p["H_i"] / (p["S_i"] * p["d"])
    if len(series["time"]):
        scal["simulated_time"] = series["time"][-1]
        if "bond_strain" in series:
            scal["max_bond_strain"] = float(np.nanmax(series["bond_strain"]))
        if "overlap_over_d" in series:
            scal["max_overlap_over_d_run"] = float(np.nanmax(series["overlap_over_d"]))
    status = "ok"
    arrays: dict = {}
    try:
        if rc != 0 or not (work / "final.dump").exists():
            raise RunFailed(_explain(err, dt) or f"LAMMPS exited with code {rc}")
        if scene_kind == "ring_compression":
            res, arrays = _measure_ring(sc, work)
        else:
            res, arrays = _measure_grains(sc, work, dt, series)
        scal.update(res)
        for k in record.REQUIRED[scene_kind]:
            if not math.isfinite(scal[k]):
                raise RunFailed(f"non-finite {k} at the end of the run")
    except RunFailed as exc:
        status = f"failed: {exc}"
        for k in record.REQUIRED[scene_kind]:
            scal[k] = np.nan
        arrays = {}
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


def _measure_grains(sc: scene.Scene, work: Path, dt: float, series: dict
                    ) -> tuple[dict, dict]:
    p = sc.params
    d, R = p["d"], p["R_mold"]
    ini = lammps_input.read_dump(work / "initial.dump")
    fin = lammps_input.read_dump(work / "final.dump")
    gi = ini["type"] == lammps_input.GRAIN
    gf = fin["type"] == lammps_input.GRAIN
    xyz_i = np.column_stack([ini["x"], ini["y"], ini["z"]])
    xyz_f = np.column_stack([fin["x"], fin["y"], fin["z"]])
    H_i = measure.column_height(xyz_i[gi], d, R)
    H_f = measure.column_height(xyz_f[gf], d, R)
    bead = fin["type"] == lammps_input.BEAD
    v = np.column_stack([fin["vx"], fin["vy"], fin["vz"]])[gf]
    m = sc.grain_mass
    om = np.column_stack([fin["omegax"], fin["omegay"], fin["omegaz"]])
    ke = 0.5 * m * (v**2).sum(1) + 0.5 * 0.1 * m * d**2 * (om[gf] ** 2).sum(1)
    grains_f = xyz_f[gf]
    res = {
        "H_i": H_i,
        "H_f": H_f,
        "H_f_over_H_i": H_f / H_i if H_i > 0 else np.nan,
        "n_grains": int(gi.sum()),
        "n_remaining": int(measure.footprint_mask(grains_f, R).sum()),
        "max_overlap_over_d": measure.max_overlap(grains_f, np.full(len(grains_f), d / 2)) / d,
        "final_ke_per_grain": float(ke.mean()) if len(ke) else 0.0,
        "max_bead_omega": float(np.abs(om[bead]).max()) if bead.any() and not sc.rigid_rings
        else 0.0,
    }
    # Atoms deliberately removed (grains fallen off a pedestal) are not lost.
    gone = series.get("grains_removed", [])
    removed = int(gone[-1]) if len(gone) else 0
    res["n_removed"] = removed
    res["lost_atoms"] = int(len(ini["id"]) - len(fin["id"]) - removed)
    arrays = {}
    if bead.any():
        arrays["loop_height_final"] = ("loop", measure.loop_heights(xyz_f[bead], fin["mol"][bead]))
    if sc.kind == "pile":
        rep = measure.repose_angle(grains_f, d)
        res.update({"repose_angle": np.degrees(rep["alpha"]),
                    "repose_angle_sigma": np.degrees(rep["alpha_sigma"]),
                    "heap_apex": rep["apex"], "repose_bins": rep["n_bins"]})
        r, s = measure.surface_profile(grains_f, d)
        arrays["surface_height"] = ("r", s, r)
    if sc.kind == "pedestal":
        sp = measure.loop_spacings(xyz_f[bead], fin["mol"][bead])
        res.update({"spacing_mean": float(sp.mean()) if len(sp) else np.nan,
                    "spacing_median": float(np.median(sp)) if len(sp) else np.nan,
                    "n_spacings": len(sp)})
        t, z = _read_loop_com(work / "loops.txt")
        if len(t):
            arrays["loop_com_z"] = (("loop_time", "loop"), z, t * dt)
    return res, arrays


def _read_loop_com(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Loop centre-of-mass heights from fix ave/time mode vector: (steps, (n_t, n_loops)).

    The file holds blocks of a "<step> <rows>" line followed by "<row> <value>" lines; a
    block cut short by the end of the run is dropped.
    """
    if not path.exists():
        return np.zeros(0), np.zeros((0, 0))
    lines = iter([ln for ln in path.read_text().splitlines()
                  if ln.strip() and not ln.startswith("#")])
    t, rows = [], []
    try:
        for head in lines:
            step, n = (int(x) for x in head.split())
            rows.append([float(next(lines).split()[1]) for _ in range(n)])
            t.append(step)
    except (StopIteration, ValueError, IndexError):
        pass  # a block cut short: everything before it is whole
    return np.array(t, float), np.array(rows)


def _measure_ring(sc: scene.Scene, work: Path) -> tuple[dict, dict]:
    """Loaded-diameter shortening per load level (loads.txt) and the ring's constants."""
    p = sc.params
    D0 = float((work / "d0.txt").read_text().split()[0])
    rows = np.array([[float(x) for x in ln.split()] for ln in
                     (work / "loads.txt").read_text().splitlines() if ln.strip()])
    F, D = rows[:, 1], rows[:, 2]
    R = sc.loops.ring_radius
    res = {"ring_radius": R, "circumference": 2 * math.pi * R, "EI": p["B"] * p["h"],
           "D0": D0, "final_ke_ring": float(rows[-1, 3]), "max_Delta": float((D0 - D).max())}
    return res, {"F": ("load", F), "Delta": ("load", D0 - D)}


def run_script(script: str, workdir: str | os.PathLike, files: dict[str, str] | None = None,
               ranks: int = 1, timeout: float = 600) -> dict[str, float]:
    """Run a small LAMMPS script; return the values it prints as ``RESULT <name> <value>``."""
    work = Path(workdir)
    work.mkdir(parents=True, exist_ok=True)
    for name, text in (files or {}).items():
        (work / name).write_text(text)
    (work / "in.lmp").write_text(script)
    cmd, env = lammps_command(ranks)
    proc = subprocess.run(cmd + ["-in", "in.lmp", "-log", "log.lammps", "-nocite"], cwd=work,
                          env=env, capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        tail = "\n".join(proc.stdout.splitlines()[-5:])
        raise RunFailed(f"LAMMPS failed ({proc.returncode}):\n{tail}")
    out = {}
    for line in proc.stdout.splitlines():
        if line.startswith("RESULT "):
            _, k, v = line.split()
            out[k] = float(v)
    return out

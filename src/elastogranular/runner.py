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
    names = ["time", "H_top", "n_footprint", "ke_per_grain", "bond_strain", "overlap_over_d"]
    if not path.exists():
        return {n: np.zeros(0) for n in names}
    rows = []
    for line in path.read_text().splitlines():
        parts = line.split()
        if len(parts) != len(names) or line.startswith("#"):
            continue
        try:
            rows.append([float(x) for x in parts])
        except ValueError:
            continue
    arr = np.array(rows) if rows else np.zeros((0, len(names)))
    return {n: arr[:, i] for i, n in enumerate(names)}


def _execute(cmd, env, cwd: Path, log: Path, progress: Callable[[str], None], t_total: float,
             timeout: float | None, label: str) -> tuple[int, str, float]:
    """Run LAMMPS, stream progress, return (exit code, last error text, wall seconds)."""
    t0 = time.perf_counter()
    err = ""
    phase = "start"
    last_report = 0.0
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
                        progress(f"[{label}] phase {phase}")
                    elif s.startswith("ERROR") or "ERROR on proc" in s:
                        err = s
                    else:
                        now = time.perf_counter()
                        t_sim = _thermo_time(s)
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
    "health_strain": f"loop bond strain above {lammps_input.STRAIN_BOUND:g}",
    "health_overlap": f"grain overlap above {lammps_input.OVERLAP_BOUND:g} d",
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
    """Simulated time from a thermo line (step time atoms ke H nfp strain), else None."""
    tok = line.split()
    if len(tok) != 7 or not tok[0].isdigit():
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


def run_column(values: dict, out_dir: str | os.PathLike, ranks: int = 1, threads: int = 1,
               timeout: float | None = None, progress: Callable[[str], None] | None = None,
               keep_files: bool = True) -> Path:
    """Validate, build, simulate, measure; write ``out_dir/record.nc``. Returns its path.

    Parameter or timestep errors raise before LAMMPS starts. A LAMMPS failure writes a
    record with status 'failed: ...' and NaN heights; an interrupt or timeout writes none.
    """
    progress = progress or (lambda s: print(s, file=sys.stderr, flush=True))
    p = params.validate(values)
    sc = scene.build_column(p)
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
    (work / "data.lmp").write_text(lammps_input.data_file(sc))
    (work / "in.lmp").write_text(lammps_input.input_script(sc, dt))
    label = params.run_id(p["mu"], p["B"], p["S_i"], p["seed"])
    t_lift = (p["H_i"] + p["d"]) / p["lift_speed"] if p["lift_speed"] > 0 else 0.0
    t_total = p["t_pour_max"] + p["t_relax"] + t_lift + p["t_settle_max"]
    progress(f"[{label}] dt = {dt:.3g} s (limited by {ts['limited_by']}), "
             f"{len(sc.grains)} grains poured, {len(sc.loops.positions)} loop beads, "
             f"{len(sc.loops.heights)} loops, ranks {ranks}, threads {threads}")
    cmd, env = lammps_command(ranks)
    cmd = cmd + ["-in", "in.lmp", "-log", "none", "-nocite"]
    env["OMP_NUM_THREADS"] = str(threads)
    if threads > 1:
        cmd += ["-sf", "omp", "-pk", "omp", str(threads)]
    rc, err, wall = _execute(cmd, env, work, out / "lammps.log", progress, t_total, timeout, label)
    log_text = (out / "lammps.log").read_text()
    steps = sum(int(m) for m in re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps",
                                           log_text))
    series = _read_series(work / "timeseries.txt")
    attrs = {
        "run_id": label,
        "scene": "column",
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
        "effects": _effects(p, sc),
    }
    scal = {"dt": dt, "wall_time": wall, "core_seconds": wall * ranks * threads,
            "steps": steps, "n_loops": len(sc.loops.heights),
            "n_beads": len(sc.loops.positions), "n_poured": len(sc.grains),
            "N_S": p["H_i"] / (p["S_i"] * p["d"])}
    if len(series["time"]):
        scal["simulated_time"] = series["time"][-1]
        scal["max_bond_strain"] = float(np.nanmax(series["bond_strain"]))
        scal["max_overlap_over_d_run"] = float(np.nanmax(series["overlap_over_d"]))
    status = "ok"
    loop_h = None
    try:
        if rc != 0 or not (work / "final.dump").exists():
            raise RunFailed(_explain(err, dt) or f"LAMMPS exited with code {rc}")
        scal.update(_measure(sc, work))
        loop_h = scal.pop("loop_heights")
        for k in ("H_f", "H_i", "final_ke_per_grain", "max_overlap_over_d"):
            if not math.isfinite(scal[k]):
                raise RunFailed(f"non-finite {k} at the end of the run")
    except RunFailed as exc:
        status = f"failed: {exc}"
        for k in ("H_i", "H_f", "H_f_over_H_i", "n_remaining"):
            scal[k] = np.nan
    attrs["status"] = status
    ds = record.build(p, scal, series, loop_h, attrs)
    if not keep_files:
        shutil.rmtree(work, ignore_errors=True)
    else:
        (work / "data.lmp").unlink(missing_ok=True)  # large and rebuilt from the parameters
    progress(f"[{label}] {status}: H_f/H_i = {scal.get('H_f_over_H_i', np.nan):.3f}, "
             f"{steps} steps in {wall:.1f} s wall")
    return record.write(ds, rec_path)


def _effects(p: dict, sc: scene.ColumnScene) -> list[str]:
    """The effects the generated input switches on (as lammps_input.contact_model decides)."""
    mu_r = p["mu"] * p["mu_r_ratio"]
    on = {
        "gravity": p["g"] > 0,
        "grain_contact": True,
        "sliding_friction": p["mu"] > 0,
        "rolling_friction": mu_r > 0 and sc.K_r > 0,
        "twisting_friction": p["mu"] > 0,
        "floor": True,
        "mold_lift": p["lift_speed"] > 0,
        "mold_instant_removal": p["lift_speed"] == 0,
        "drop_impact": p["drop_height"] > 0,
        "loops_stretching": len(sc.loops.bonds) > 0,
        "loops_bending": sc.loops.angle_b > 0,
        "settle_stop": p["ke_rest"] > 0,
    }
    return [k for k, v in on.items() if v]


def _measure(sc: scene.ColumnScene, work: Path) -> dict:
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
    return {
        "H_i": H_i,
        "H_f": H_f,
        "H_f_over_H_i": H_f / H_i if H_i > 0 else np.nan,
        "n_grains": int(gi.sum()),
        "n_remaining": int(measure.footprint_mask(grains_f, R).sum()),
        "lost_atoms": int(len(ini["id"]) - len(fin["id"])),
        "max_overlap_over_d": measure.max_overlap(grains_f, np.full(len(grains_f), d / 2)) / d,
        "final_ke_per_grain": float(ke.mean()) if len(ke) else 0.0,
        "max_bead_omega": float(np.abs(om[bead]).max()) if bead.any() else 0.0,
        "loop_heights": measure.loop_heights(xyz_f[bead], fin["mol"][bead]) if bead.any()
        else np.zeros(0),
    }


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

"""Starting LAMMPS: the wheel's binary on MPI ranks, its Python module, one run's process
(progress, timeout, interrupt) and small scripts that print their results."""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import time
from collections.abc import Callable
from importlib import metadata
from pathlib import Path

from . import lammps_output as out_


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


def execute(cmd, env, cwd: Path, log: Path, progress: Callable[[str], None], t_total: float,
             timeout: float | None, label: str, starts: dict | None = None
             ) -> tuple[int, str, float, float]:
    """Run LAMMPS, stream progress, return (exit code, last error text, wall seconds, CPU
    seconds of the process tree). ``starts`` (if given) receives each phase's simulated
    start time."""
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
                        f = s.split()
                        phase = f[1]
                        if starts is not None:
                            # the time the marker prints; else the last thermo line's
                            starts[phase] = float(f[3]) if len(f) > 3 else t_sim_last
                        progress(f"[{label}] phase {phase} at simulated {t_sim_last:.3f} s of "
                                 f"at most {t_total:.3f} s, wall {time.perf_counter() - t0:.0f} s")
                    elif out_.is_error(s):
                        err = s
                    else:
                        now = time.perf_counter()
                        t_sim = out_.thermo_time(s)
                        t_sim_last = t_sim if t_sim is not None else t_sim_last
                        if t_sim is not None and now - last_report > 5:
                            last_report = now
                            progress(f"[{label}] {phase}: simulated {t_sim:.3f} s of at most "
                                     f"{t_total:.3f} s, wall {now - t0:.0f} s")
                    if timeout and time.perf_counter() - t0 > timeout:
                        _kill(proc)
                        raise RunFailed(f"timeout after {timeout:.0f} s wall in phase {phase}")
                # wait4: the exit status and the CPU time of LAMMPS (and, with MPI, of the
                # ranks mpiexec reaped), which other load on the machine does not inflate
                _, status, usage = os.wait4(proc.pid, 0)
                rc = proc.returncode = os.waitstatus_to_exitcode(status)
            except BaseException:
                _kill(proc)
                raise
    return rc, err, time.perf_counter() - t0, usage.ru_utime + usage.ru_stime


def _kill(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()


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

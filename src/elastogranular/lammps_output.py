"""Reading what LAMMPS writes: the log, time series, dumps, per-loop and per-load files.

Every file a scene's effects make LAMMPS write is read here and nowhere else:
- ``lammps.log`` (stdout): steps run, LAMMPS date, health halts and blow-ups (``explain``),
  simulated time of thermo lines (``thermo_time``, for progress);
- ``timeseries.txt`` and ``plate.txt`` (fix print, columns named by its title line):
  ``read_series``;
- custom dumps (``initial.dump``, ``final.dump``, ``traj.dump``): ``read_dumps``,
  ``read_dump``, ``particles``, ``read_trajectory``;
- ``loops.txt`` (fix ave/time mode vector, loop centres of mass): ``read_loop_com``;
- ``loads.txt`` and ``d0.txt`` (ring compression): ``read_loads``.
Readers return plain numpy data; they measure nothing (measure.py does).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from .effects import grains as fx_grains
from .effects import loops as fx_loops

HEALTH = {
    "health_nan": "NaN in energies, bond lengths or column height",
    "health_ke": "mean grain kinetic energy above the largest starting potential energy",
    "health_strain": f"loop bond strain above {fx_loops.STRAIN_BOUND:g}",
    "health_overlap": f"grain overlap above {fx_grains.OVERLAP_BOUND:g} d",
}

BLOWUP = ("Too many neighbor bins", "Out of range atoms", "missing on proc", "Lost atoms",
          "Non-numeric", "nan")


def explain(err: str, dt: float) -> str:
    """Prefix LAMMPS's halt message with what the breached health check means."""
    m = re.search(r"fix-id (health_\w+) met on step (\d+) with value (\S+)", err)
    if not m:
        if any(x in err for x in BLOWUP):
            return f"numerical blow-up between health checks (atoms flew apart): {err}"
        return err
    step = int(m.group(2))
    return (f"health check {m.group(1)} ({HEALTH.get(m.group(1), '')}) breached at step "
            f"{step} (t = {step * dt:.4g} s), value {m.group(3)}")


def is_error(line: str) -> bool:
    s = line.strip()
    return s.startswith("ERROR") or "ERROR on proc" in s


def thermo_time(line: str) -> float | None:
    """Simulated time from a thermo line (step time atoms cpu), else None."""
    tok = line.split()
    if len(tok) != 4 or not tok[0].isdigit():
        return None
    try:
        return float(tok[1])
    except ValueError:
        return None


def log_steps(log_text: str) -> int:
    """Timesteps run, summed over every ``run`` of the log."""
    return sum(int(m) for m in re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps",
                                          log_text))


SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other")


def log_profile(log_text: str) -> list[dict]:
    """Each ``run`` of the log with the phase it ran in (the last ``PHASE <name>`` marker
    before it): its steps, loop seconds and the seconds LAMMPS's timer gives each section
    (SECTIONS; the average over ranks)."""
    out: list[dict] = []
    phase = "start"
    row: dict | None = None
    for line in log_text.splitlines():
        if line.startswith("PHASE "):
            phase = line.split()[1]
        m = re.match(r"Loop time of (\S+) on \d+ procs for (\d+) steps", line)
        if m:
            row = {"phase": phase, "loop_s": float(m.group(1)), "steps": int(m.group(2)),
                   **dict.fromkeys(SECTIONS, 0.0)}
            out.append(row)
            continue
        tok = [t.strip() for t in line.split("|")]
        if row is not None and len(tok) == 6 and tok[0] in SECTIONS:
            # min | avg | max | %varavg | %total ("Other" has only its average)
            row[tok[0]] = float(tok[2])
    return out


def log_date(log_text: str) -> str:
    """The LAMMPS version date the log starts with, e.g. '22 Jul 2025 - Update 4'."""
    m = re.search(r"LAMMPS \(([^)]*)\)", log_text)
    return m.group(1) if m else ""


def read_series(path: str | Path) -> dict[str, np.ndarray]:
    """The time series a scene's effects print (columns named by the file's title line).

    Lines that do not parse (a line cut short by a halt) are skipped."""
    path = Path(path)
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


def read_dumps(path: str | Path):
    """(timestep, columns keyed by name) for each frame of a LAMMPS custom dump."""
    lines = Path(path).read_text().splitlines()
    i = 0
    while i < len(lines):
        step, n = int(lines[i + 1]), int(lines[i + 3])
        names = lines[i + 8].split()[2:]
        rows = [r.split() for r in lines[i + 9:i + 9 + n]]
        arr = np.array(rows, dtype=float) if rows else np.zeros((0, len(names)))
        yield step, {k: arr[:, j] for j, k in enumerate(names)}
        i += 9 + n


def read_dump(path: str | Path) -> dict[str, np.ndarray]:
    """Columns of a single-snapshot LAMMPS custom dump as arrays keyed by name."""
    return next(read_dumps(path))[1]


def particles(columns: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Positions (n, 3), radii, types, loop ids (0 for grains) and atom ids (-1 if the dump
    has none) from dump columns."""
    n = len(columns["x"])
    return {"xyz": np.column_stack([columns["x"], columns["y"], columns["z"]]),
            "id": np.asarray(columns.get("id", np.full(n, -1))).astype(int),
            "radius": np.asarray(columns["radius"], float),
            "type": np.asarray(columns["type"]).astype(int),
            "mol": np.asarray(columns.get("mol", np.zeros(n))).astype(int)}


def read_trajectory(path: str | Path, dt: float) -> tuple[np.ndarray, dict]:
    """A trajectory dump as (frame times [s], {position, radius, type}: (dims, array)).

    Frames hold fewer particles after the trim, so slots past a frame's count are NaN
    (type 0)."""
    frames = [(step, particles(cols)) for step, cols in read_dumps(path)]
    n = max((len(f["type"]) for _, f in frames), default=0)
    pos = np.full((len(frames), n, 3), np.nan)
    rad = np.full((len(frames), n), np.nan)
    typ = np.zeros((len(frames), n))
    for k, (_, f) in enumerate(frames):
        m = len(f["type"])
        pos[k, :m], rad[k, :m], typ[k, :m] = f["xyz"], f["radius"], f["type"]
    t = np.array([step * dt for step, _ in frames])
    return t, {"position": (("frame", "slot", "xyz"), pos),
               "radius": (("frame", "slot"), rad), "type": (("frame", "slot"), typ)}


def read_loop_com(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Loop centre-of-mass heights from fix ave/time mode vector: (steps, (n_t, n_loops)).

    The file holds blocks of a "<step> <rows>" line followed by "<row> <value>" lines; a
    block cut short by the end of the run is dropped.
    """
    path = Path(path)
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


def read_loads(loads: str | Path, d0: str | Path) -> dict[str, np.ndarray | float]:
    """Ring compression: per load level the force F, loaded diameter D and bead KE; and the
    unloaded diameter D0 (d0.txt)."""
    rows = np.array([[float(x) for x in ln.split()] for ln in
                     Path(loads).read_text().splitlines() if ln.strip()])
    return {"level": rows[:, 0].astype(int), "F": rows[:, 1], "D": rows[:, 2],
            "ke": rows[:, 3], "D0": float(Path(d0).read_text().split()[0])}

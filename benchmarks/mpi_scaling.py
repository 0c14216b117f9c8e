"""What to ask the scheduler for: one column 10x the default, on 1 and 2 MPI ranks (and threads).

The column is taller and wider than the paper's (R = 8 cm, H_i = 40 cm: about ten times
the grains and five times the loop beads), run with the standard numerics but a short
protocol (mold lifted at 0.5 m/s, short settling) since only throughput is measured.
Configurations run one after the other in this process, so their ratio is measured
side by side. Prints a table and writes results/benchmarks/mpi_scaling.json.

    python benchmarks/mpi_scaling.py
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from elastogranular import config, record, runner

BIG = {"R_mold": 0.08, "H_i": 0.40}
SHORT = {"t_pour_max": 0.3, "t_relax": 0.02, "t_settle_max": 0.1, "ke_rest": 0.0}
FAST_LIFT = {"lift_speed": 0.5}


def main():
    p = config.resolve({"scene": BIG, "numerics": SHORT, "protocol": FAST_LIFT},
                       {"mu": 0.4, "B": 0.166, "S_i": 1.0, "seed": 1})
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for ranks, threads in ((1, 1), (2, 1), (1, 2)):
            ds = record.read(runner.run_column(p, Path(tmp) / f"r{ranks}t{threads}", ranks=ranks,
                                               threads=threads, progress=lambda s: None))
            n = float(ds["n_poured"]) + float(ds["n_beads"])
            wall, steps = float(ds["wall_time"]), float(ds["steps"])
            rows.append({"ranks": ranks, "threads": threads, "status": ds.attrs["status"],
                         "particles_poured": n, "steps": steps, "wall_s": wall,
                         "steps_per_s": steps / wall, "particle_steps_per_s": n * steps / wall})
            r = rows[-1]
            print(f"ranks {ranks} threads {threads}: {r['particles_poured']:.0f} particles, "
                  f"{steps:.0f} steps in {wall:.1f} s = {r['steps_per_s']:.0f} steps/s, "
                  f"{r['particle_steps_per_s']:.3g} particle-steps/s ({r['status']})", flush=True)
    base = rows[0]["steps_per_s"]
    for r in rows[1:]:
        print(f"speed-up vs 1 rank, 1 thread: ranks {r['ranks']} threads {r['threads']}: "
              f"{r['steps_per_s'] / base:.2f}x (steps/s)")
    _output.write("mpi_scaling", rows)


if __name__ == "__main__":
    main()

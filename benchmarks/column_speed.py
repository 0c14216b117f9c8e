"""Cost of one paper-size column: wall time, steps/s and particle-steps/s.

Runs the full protocol at the default (standard) numerics for S_i = 1 d and 2 d, on
1 and 2 MPI ranks, one after the other so each has the machine to itself, and projects
the cost of the paper-faithful reference numerics (a full reference column is about an
hour): its steps for the whole protocol x its particles, at the particle-steps/s measured
here. Prints a table and writes results/benchmarks/column_speed.json.

    python benchmarks/column_speed.py [--quick]
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from elastogranular import config, record, runner, scene, timestep


def one(sweep, ranks, workdir, **overrides):
    p = config.resolve({"preset": overrides.pop("preset", "standard"), "numerics": overrides},
                    sweep)
    ds = record.read(runner.run_column(p, workdir, ranks=ranks, progress=lambda s: None))
    n_part = float(ds["n_grains"]) + float(ds["n_beads"])
    # One column's whole protocol: its own pour (run first, shared_pour) and the lift.
    pour_s, pour_n = (float(ds["pour_wall_time"]), float(ds["pour_steps"])) if (
        ds.attrs.get("pour_protocol") == "own") else (0.0, 0.0)
    wall, steps = float(ds["wall_time"]) + pour_s, float(ds["steps"]) + pour_n
    return {"S_i_d": sweep["S_i"], "ranks": ranks, "preset": p.get("_preset", ""),
            "status": ds.attrs["status"], "wall_s": wall, "core_s": wall * ranks,
            "steps": steps, "dt": float(ds["dt"]), "particles": n_part,
            "steps_per_s": steps / wall, "particle_steps_per_s": n_part * steps / wall,
            "simulated_s": float(ds["simulated_time"]),
            "H_f_over_H_i": float(ds["H_f_over_H_i"])}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="S_i = 1 d only, 1 rank")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for S in ((1.0,) if a.quick else (1.0, 2.0)):
            for ranks in ((1,) if a.quick else (1, 2)):
                sweep = {"mu": 0.4, "B": 0.166, "S_i": S, "seed": 1}
                r = one(sweep, ranks, Path(tmp) / f"s{S}_r{ranks}")
                r["preset"] = "standard"
                rows.append(r)
                print(json.dumps(r), flush=True)
    # Reference numerics: a full paper-faithful column costs about an hour, so its cost is
    # projected: its step count for the whole protocol (dt from the reference preset) times
    # its particle count, at the particle-steps/s measured above for the standard column.
    # ... lifted at the paper's 20 mm/s
    ref_p = config.resolve({"preset": "reference", "protocol": {"lift_speed": 0.02}},
                           {"mu": 0.4, "B": 0.166, "S_i": 1.0, "seed": 1})
    ref_dt = timestep.choose(scene.build_column(ref_p))["dt"]
    std1 = rows[0]
    n_ref = std1["particles"] - len(scene.build_column(
        config.resolve({}, {"mu": 0.4, "B": 0.166, "S_i": 1.0, "seed": 1})).loops.positions) + len(
        scene.build_column(ref_p).loops.positions)
    lift = ref_p["H_i"] + ref_p["d"]  # the mold's travel [m]
    std_lift = config.resolve({}, {"mu": 0.4, "B": 0.166, "S_i": 1.0, "seed": 1})["lift_speed"]
    t_full = std1["simulated_s"] - lift / std_lift + lift / ref_p["lift_speed"]
    steps = t_full / ref_dt
    wall = n_ref * steps / std1["particle_steps_per_s"]
    rows.append({"preset": "reference (projected)", "S_i_d": 1.0, "ranks": 1, "dt": ref_dt,
                 "steps": steps, "wall_s": wall, "core_s": wall, "particles": n_ref,
                 "steps_per_s": steps / wall, "particle_steps_per_s": std1["particle_steps_per_s"],
                 "simulated_s": t_full, "H_f_over_H_i": float("nan"), "status": "projected"})
    hdr = (f"{'preset':<22}{'S_i/d':>6}{'ranks':>6}{'dt [s]':>10}{'steps':>10}{'wall [s]':>10}"
           f"{'core-min':>9}{'steps/s':>10}{'part-steps/s':>14}{'H_f/H_i':>8}")
    print(hdr)
    for r in rows:
        print(f"{r['preset']:<22}{r['S_i_d']:>6.2f}{r['ranks']:>6d}{r['dt']:>10.2e}"
              f"{r['steps']:>10.3g}{r['wall_s']:>10.1f}{r['core_s'] / 60:>9.2f}"
              f"{r['steps_per_s']:>10.0f}{r['particle_steps_per_s']:>14.3g}"
              f"{r['H_f_over_H_i']:>8.3f}")
    std = {(r["S_i_d"], r["ranks"]): r for r in rows if r["preset"] == "standard"}
    if (1.0, 2) in std:
        for S in (1.0, 2.0):
            print(f"speed-up 1 -> 2 ranks at S_i = {S:g} d: "
                  f"{std[(S, 2)]['steps_per_s'] / std[(S, 1)]['steps_per_s']:.2f}x in steps/s "
                  "(runs on different rank counts diverge, so their step counts differ)")
    print(f"reference / standard cost (S_i = 1 d, 1 rank): "
          f"{rows[-1]['core_s'] / std[(1.0, 1)]['core_s']:.0f}x (reference projected)")
    _output.write("column_speed", rows)


if __name__ == "__main__":
    main()

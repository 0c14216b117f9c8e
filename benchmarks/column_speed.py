"""Cost of one paper-size column: wall time, steps/s and particle-steps/s.

Runs the full protocol at the default (standard) numerics for S_i = 1 d and 2 d, on
1 and 2 MPI ranks, one after the other so each has the machine to itself, and projects
the cost of the paper-faithful reference numerics from their measured throughput on a
short run (a full reference column is about an hour). Prints a table and writes
results/benchmarks/column_speed.json.

    python benchmarks/column_speed.py [--quick]
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

from elastogranular import cli, presets, record, runner


def one(sweep, ranks, workdir, **overrides):
    p = cli.resolve({"preset": overrides.pop("preset", "standard"), "numerics": overrides},
                    sweep)
    ds = record.read(runner.run_column(p, workdir, ranks=ranks, progress=lambda s: None))
    n_part = float(ds["n_grains"]) + float(ds["n_beads"])
    wall, steps = float(ds["wall_time"]), float(ds["steps"])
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
        # Reference numerics: measure throughput on a short run, project the full protocol.
        ref = presets.numerics("reference")
        short = {"preset": "reference", "t_pour_max": 0.01, "t_relax": 0.0, "lift_speed": 0.0,
                 "t_settle_max": 0.01, "ke_rest": 0.0}
        r = one({"mu": 0.4, "B": 0.166, "S_i": 1.0, "seed": 1}, 1, Path(tmp) / "ref", **short)
        t_full = (0.3 + ref["t_relax"] + (0.16 + 0.0115) / ref["lift_speed"] + 1.0)
        r.update(preset="reference (projected)", simulated_s=t_full,
                 steps=t_full / r["dt"], wall_s=t_full / r["dt"] / r["steps_per_s"])
        r["core_s"] = r["wall_s"]
        rows.append(r)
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
                  f"{std[(S, 1)]['wall_s'] / std[(S, 2)]['wall_s']:.2f}x")
    print(f"reference / standard cost (S_i = 1 d, 1 rank): "
          f"{rows[-1]['core_s'] / std[(1.0, 1)]['core_s']:.0f}x (reference projected)")
    out = Path("results/benchmarks/column_speed.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()

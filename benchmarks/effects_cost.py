"""What simulating only the needed effects saves: needed-only vs every effect switched on.

For three scenes at paper size and standard numerics, the same run twice, one after the
other on one rank: with the effects the scene calls for, and with every effect switched on
at physically equivalent settings (scenes.py, ``everything``): friction models written
with mu = 0, the lifted mold kept as a wall above the settling column, and for the
pedestal the ground at its foot with the fallen grains kept in the simulation.
Prints wall times, steps/s and their ratio; writes results/benchmarks/effects_cost.json.

    python benchmarks/effects_cost.py [--quick]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from elastogranular import config, record, runner

CASES = {
    "column": ("column", {"mu": 0.3, "B": 0.166, "S_i": 2.0, "seed": 1}),
    "frictionless column": ("column", {"mu": 0.0, "B": 0.166, "S_i": 1.0, "seed": 1}),
    "pedestal": ("pedestal", {"mu": 0.3, "B": 0.166, "S_i": 4.0, "seed": 1}),
}


def one(kind, sweep, everything, work, scene_over):
    # Inline pours on both sides: the all-on baseline pours in its own run, so the
    # only-needed run must too, or the comparison would leave its pour out.
    p = config.resolve({"preset": "standard", "scene": scene_over,
                        "numerics": {"shared_pour": False}}, sweep, scene=kind)
    ds = record.read(runner.run_scene(p, work, kind, everything=everything,
                                      progress=lambda s: None, keep_files=False))
    return {"status": ds.attrs["status"], "wall_s": float(ds["wall_time"]),
            "steps": float(ds["steps"]), "simulated_s": float(ds["simulated_time"]),
            "H_f_over_H_i": float(ds["H_f_over_H_i"]),
            "effects": ds.attrs["effects"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="small geometry (R 2.5 cm, H 6 cm)")
    a = ap.parse_args()
    scene_over = {"R_mold": 0.025, "H_i": 0.06} if a.quick else {}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, (kind, sweep) in CASES.items():
            need = one(kind, sweep, False, Path(tmp) / f"{kind}n", scene_over)
            allon = one(kind, sweep, True, Path(tmp) / f"{kind}a", scene_over)
            rows.append({"case": name, "scene": kind, **sweep, "needed": need, "all_on": allon,
                         "wall_ratio": allon["wall_s"] / need["wall_s"],
                         "steps_per_s_ratio": (need["steps"] / need["wall_s"])
                         / (allon["steps"] / allon["wall_s"])})
    print(f"{'case':22s} {'needed [s]':>10s} {'all on [s]':>10s} {'ratio':>6s} "
          f"{'steps/s ratio':>13s} {'H_f/H_i needed, all on':>24s}")
    for r in rows:
        print(f"{r['case']:22s} {r['needed']['wall_s']:10.1f} {r['all_on']['wall_s']:10.1f} "
              f"{r['wall_ratio']:6.2f} {r['steps_per_s_ratio']:13.2f} "
              f"{r['needed']['H_f_over_H_i']:11.3f} {r['all_on']['H_f_over_H_i']:11.3f}")
    print(f"written {_output.write('effects_cost', rows)}")


if __name__ == "__main__":
    main()

"""Does the helix need torsion, and is the scaled torsion converged? The small test column
(R = 2.5 cm, H_i = 6 cm, mu = 0.5, P = S_i = 1 d) with loops and with a helix, at the
strings' B and at a stiff rod's, the helix with no torsion and with torsion_stiffness_scale
0.01 and 0.1 of GJ = EI/(1 + nu_l). Prints H_f/H_i, the grains kept, the step and the CPU
seconds of each, side by side; writes results/benchmarks/helix_torsion.json.

    python benchmarks/helix_torsion.py --seeds 1 2
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from elastogranular import record, runner

SMALL = {"R_mold": 0.025, "H_i": 0.06}


def one(scene: str, values: dict, where: Path) -> dict:
    ds = record.read(runner.run_scene(values, where, scene, keep_files=False))
    return {"scene": scene, **{k: values.get(k) for k in ("B", "seed")},
            "torsion_stiffness_scale": values.get("torsion_stiffness_scale"),
            "status": ds.attrs["status"], "H_f_over_H_i": float(ds["H_f_over_H_i"]),
            "kept": float(ds["n_remaining"]) / float(ds["n_grains"]),
            "dt": float(ds["dt"]), "cpu_s": float(ds["cpu_seconds"])}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mu", type=float, default=0.5)
    ap.add_argument("--pitch", type=float, default=1.0, help="S_i of both [d]")
    ap.add_argument("--B", type=float, nargs="+", default=[0.166, 1.66])
    ap.add_argument("--torsion", type=float, nargs="+", default=[0.0, 0.01, 0.1])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1])
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in args.seeds:
            for B in args.B:
                base = {**SMALL, "mu": args.mu, "B": B, "S_i": args.pitch, "seed": seed}
                rows.append(one("column", base, Path(tmp) / f"c{B}_{seed}"))
                for t in args.torsion:
                    rows.append(one("helix", {**base, "torsion_stiffness_scale": t},
                                    Path(tmp) / f"h{B}_{t}_{seed}"))
    print("scene   B [J]  seed  torsion  H_f/H_i  kept   dt [s]    CPU-s")
    for r in rows:
        t = "-" if r["torsion_stiffness_scale"] is None else f"{r['torsion_stiffness_scale']:g}"
        print(f"{r['scene']:<7} {r['B']:<6g} {r['seed']:<5} {t:<8} {r['H_f_over_H_i']:.3f}"
              f"    {r['kept']:.3f}  {r['dt']:.2e}  {r['cpu_s']:.1f}")
    path = _output.write("helix_torsion", [{"mu": args.mu, "pitch": args.pitch, "rows": rows}])
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""How much torsion does a helix need to bear a plate? The small test column (R = 2.5 cm,
H_i = 6 cm, mu = 0.5, pitch = S_i = 1 d) under the plate (plate_speed 0.01 m/s, strain_max
0.08, stress_max 5e5 Pa, the strings' true EA): loops of the strings' B, and a stiff helix
(B = 1.66 J) at torsion_stiffness_scale 0.01, 0.1 and 1 of GJ = EI/(1 + nu_l). An open rod
holds the grains' push only through its bending and torsion (its tension vanishes at its
free ends), so too soft a torsion lets it unwind. Prints H_f/H_i before the plate, the
peak stress (a lower bound where the column still bore it), the failure mode, the step and
the CPU seconds of each, side by side; writes results/benchmarks/helix_compression.json.

    python benchmarks/helix_compression.py --seeds 1
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from elastogranular import measure, record, runner

SMALL = {"R_mold": 0.025, "H_i": 0.06, "bond_stiffness_scale": 1.0, "plate_speed": 0.01,
         "strain_max": 0.08, "stress_max": 5e5}


def one(scene: str, values: dict, where: Path) -> dict:
    ds = record.read(runner.run_scene(values, where, scene, keep_files=False))
    ok = ds.attrs["status"] == "ok"
    return {"scene": scene, **{k: values.get(k) for k in ("B", "seed")},
            "torsion_stiffness_scale": values.get("torsion_stiffness_scale"),
            "status": ds.attrs["status"],
            "H_f_over_H_i": float(ds["H_f_over_H_i"]) if ok else None,
            "peak_stress": float(ds["peak_stress"]) if ok else None,
            "peak_is_bound": int(ds["peak_is_bound"]) if ok else None,
            "failure_mode": measure.FAILURE_MODES[int(ds["failure_mode"])] if ok else None,
            "dt": float(ds["dt"]), "cpu_s": float(ds["cpu_seconds"])}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mu", type=float, default=0.5)
    ap.add_argument("--pitch", type=float, default=1.0, help="S_i of both [d]")
    ap.add_argument("--B-strings", type=float, default=0.166)
    ap.add_argument("--B-helix", type=float, default=1.66)
    ap.add_argument("--torsion", type=float, nargs="+", default=[0.01, 0.1, 1.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1])
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in args.seeds:
            base = {**SMALL, "mu": args.mu, "S_i": args.pitch, "seed": seed}
            rows.append(one("compression", {**base, "B": args.B_strings},
                            Path(tmp) / f"c{seed}"))
            for t in args.torsion:
                rows.append(one("compression_helix", {**base, "B": args.B_helix,
                                                      "torsion_stiffness_scale": t},
                                Path(tmp) / f"h{t}_{seed}"))
    print("scene              B [J]  seed  torsion  H_f/H_i  peak [kPa]  failure"
          "             dt [s]    CPU-s")
    for r in rows:
        t = "-" if r["torsion_stiffness_scale"] is None else f"{r['torsion_stiffness_scale']:g}"
        if r["status"] != "ok":
            print(f"{r['scene']:<18} {r['B']:<6g} {r['seed']:<5} {t:<8} {r['status']}")
            continue
        peak = f"{'>=' if r['peak_is_bound'] else '  '}{r['peak_stress'] / 1e3:.3g}"
        print(f"{r['scene']:<18} {r['B']:<6g} {r['seed']:<5} {t:<8} {r['H_f_over_H_i']:.3f}"
              f"    {peak:<10}  {r['failure_mode']:<18}  {r['dt']:.2e}  {r['cpu_s']:.1f}")
    path = _output.write("helix_compression", [{"mu": args.mu, "pitch": args.pitch,
                                                "rows": rows}])
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

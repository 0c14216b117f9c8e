"""How close the automatic timestep is to the real stability limit, per hard case.

For each hard case (small geometry, seconds per run) the largest dt at which a short run
stays healthy is found by bisection (in log dt, between dt_auto and 32 dt_auto) and
printed beside dt_auto. Healthy = the run finishes with status ok (no health breach:
kinetic energy, bond strain, overlap, NaN, lost atoms). A margin of 2-5x means the
criterion is safe without being wasteful.

    python benchmarks/stability_margin.py [--iterations 5]
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)
from hard_cases import CASES  # noqa: E402

from elastogranular import config, record, runner, scene, timestep  # noqa: E402

SHORT = {"t_pour_max": 0.25, "t_relax": 0.02, "t_settle_max": 0.25}
FAST_LIFT = {"lift_speed": 0.5}


def healthy(vals: dict, dt: float, work: Path) -> bool:
    p = dict(vals, dt=dt, dt_override=True)
    ds = record.read(runner.run_column(p, work, progress=lambda s: None))
    return ds.attrs["status"] == "ok"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--iterations", type=int, default=5)
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, case in CASES.items():
            vals = config.resolve({"numerics": SHORT, "protocol": FAST_LIFT}, {**case})
            auto = timestep.choose(scene.build_column(vals))
            dt0 = auto["dt_auto"]
            lo, hi = 0.0, math.log(32.0)  # log(dt/dt0): lo known healthy, hi assumed not
            if not healthy(vals, dt0, Path(tmp) / name):
                rows.append({"case": name, "dt_auto": dt0, "dt_max": float("nan"),
                             "limited_by": auto["limited_by"], "note": "unhealthy at dt_auto"})
                continue
            if healthy(vals, dt0 * 32, Path(tmp) / name):
                lo = hi
            else:
                for _ in range(a.iterations):
                    mid = 0.5 * (lo + hi)
                    if healthy(vals, dt0 * math.exp(mid), Path(tmp) / name):
                        lo = mid
                    else:
                        hi = mid
            rows.append({"case": name, "dt_auto": dt0, "dt_max": dt0 * math.exp(lo),
                         "limited_by": auto["limited_by"], "note": ""})
            r = rows[-1]
            print(f"{name:<18} dt_auto {r['dt_auto']:.2e} s ({r['limited_by']}), largest healthy "
                  f"dt {r['dt_max']:.2e} s, margin {r['dt_max'] / r['dt_auto']:.1f}x", flush=True)
    print()
    print("| case | dt_auto [s] | set by | largest healthy dt [s] | margin |")
    print("|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['case']} | {r['dt_auto']:.2e} | {r['limited_by']} | {r['dt_max']:.2e} | "
              f"{r['dt_max'] / r['dt_auto']:.1f}x {r['note']} |")
    _output.write("stability_margin", rows)


if __name__ == "__main__":
    main()

"""How often the paired difference of two protocols' S_c covers the true shift.

Synthetic comparisons (designs.paired_coverage): each pour's switch point under the
reference protocol is drawn from N(mean, sd); under the other protocol it moves by
``shift`` plus the pour's own response, N(0, sd_shift). Both are bracketed by one design
and reading.paired_difference reads the mean shift with its 90 % interval, as
protocol_scores does for benchmarks/lift_protocols.py. Designs:
- ``grid``: the spacings lift_protocols.py ran, 1-2 d in 0.25 d steps, no refinement;
- ``default``: the default study's start grid and bisection to 0.1 d (4 rounds);
- ``staircase``: 0.125 d steps from the truth (refine.design staircase, pilot at S_c).
Prints coverage and the median half-width per (design, sd_shift, shift, seeds); writes
results/benchmarks/paired_coverage.json.

    python benchmarks/paired_coverage.py [--studies 1000]
"""

from __future__ import annotations

import argparse
import time

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from elastogranular import designs

DESIGNS = {
    "grid": designs.Design("grid 1-2 d in 0.25 d steps, no refinement",
                           (1.0, 1.25, 1.5, 1.75, 2.0), 0.25, 0),
    "default": designs.Design("default: start 0.5-4 d, bisection to 0.1 d, 4 rounds",
                              (0.5, 1.0, 1.5, 2.0, 3.0, 4.0), 0.1, 4),
    "staircase": designs.Design("staircase, 0.125 d steps from S_c", (0.0,), 0.125, 8,
                                around_pilot=True, expand=True),
}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--studies", type=int, default=1000)
    ap.add_argument("--mean", type=float, default=1.55, help="S_c under the reference [d]")
    ap.add_argument("--sd", type=float, default=0.15, help="the pours' spread [d]")
    ap.add_argument("--sd-shift", type=float, nargs="+", default=[0.0, 0.1, 0.2])
    ap.add_argument("--shift", type=float, nargs="+", default=[0.0, 0.15])
    ap.add_argument("--seeds", type=int, nargs="+", default=[3, 5, 10, 20])
    a = ap.parse_args()
    rows, t0 = [], time.time()
    for key, des in DESIGNS.items():
        for sds in a.sd_shift:
            for sh in a.shift:
                for n in a.seeds:
                    r = designs.paired_coverage(a.mean, a.sd, sh, sds, n, des, a.studies,
                                                0.9, rng_seed=n)
                    rows.append({"design": key, "design_name": des.name, "sd_shift_d": sds,
                                 "shift_d": sh, "seeds": n, "studies": a.studies,
                                 "mean_d": a.mean, "sd_d": a.sd, "level": 0.9, **r})
                    print(f"{key:9s} sd_shift {sds:4.2f} shift {sh:4.2f} {n:2d} seeds: covers "
                          f"{r['coverage']:.3f}, half-width {r['half_width']:.3f} d "
                          f"({r['n_bound']} bounds)", flush=True)
    print(f"wrote {_output.write('paired_coverage', rows)} ({time.time() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Does the staircase design's interval cover? Two-stage synthetic studies, as
refine.design staircase runs them: each line's first 3 seeds (refine.pilot_seeds) on the
default design (start grid 0.5-4 d, bisection to 0.1 d, 4 rounds), their censored-MLE S_c
the pilot, the other seeds stepping from it by refine.step (doubling while censored) and
bisected to the step. Switch points N(mean, sd) at a narrow and a wide committed line's
spread (the default study's mu = 0.3 and 0.55, switch_mle's fitted sigma), for steps of
0.25 and 0.125 d and 5, 10 and 20 seeds: coverage of the 90 % interval, its median
half-width, and columns a study. Writes results/benchmarks/staircase_coverage.json.

    python benchmarks/staircase_coverage.py [--studies 2000]
"""

from __future__ import annotations

import argparse
import time

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from elastogranular import designs

DEFAULT = designs.Design("default", (0.5, 1.0, 1.5, 2.0, 3.0, 4.0), 0.1, 4)
SPREADS = ((1.64, 0.11), (1.72, 0.29))  # the default study's mu 0.3 and 0.55 lines
STEPS = (0.25, 0.125)


def staircase(step: float) -> designs.Design:
    return designs.Design(f"staircase, {step:g} d steps", (0.0,), step, 8, around_pilot=True,
                          expand=True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--studies", type=int, default=2000)
    a = ap.parse_args()
    rows, t0 = [], time.time()
    for step in STEPS:
        for mean, sd in SPREADS:
            for n in (5, 10, 20):
                r = designs.coverage(mean, sd, n, staircase(step), a.studies, 0.9,
                                     rng_seed=n, pilot_design=DEFAULT)
                rows.append({"step_d": step, "mean_d": mean, "sd_d": sd, "seeds": n,
                             "studies": a.studies, "pilot_seeds": 3, **r})
                print(f"step {step:g} d, N({mean:g}, {sd:g}), {n} seeds: covers "
                      f"{100 * r['coverage']:.1f} %, half-width {r['half_width']:.3f} d, "
                      f"{r['columns']:.1f} columns", flush=True)
    print(f"wrote {_output.write('staircase_coverage', rows)} ({time.time() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""How often a 90 % interval of S_c covers the truth: the censored MLE against the seed
bootstrap it replaces, and adding seeds until an interval is narrow (optional stopping).

Synthetic studies (designs.py): each seed's switch point is drawn from N(mean, sd) and
bracketed by the default study's design (start grid 0.5-4 d, bisection to 0.1 d, 4
rounds), exactly as the refinement checkpoint brackets it. Per seed count:
- ``mle``: switch_mle.fit, the t-calibrated profile-likelihood interval (what
  critical_spacing.nc reports as S_c_mle / S_c_escape);
- ``bootstrap``: refine.transition, the percentile seed bootstrap of bracket midpoints
  (S_c_transition, the estimate this replaces);
- ``sequential``: start at 3 seeds and add one at a time until the MLE half-width is
  at most ``--target`` d or ``--max-seeds`` are reached, as the paper study's
  ``more_seeds`` did: the coverage of that rule, and the seeds it ended at.
Writes results/benchmarks/coverage.json.

    python benchmarks/coverage.py [--studies 2000]
"""

from __future__ import annotations

import argparse
import time

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)
import numpy as np

from elastogranular import designs, refine, switch_mle

DEFAULT = designs.Design("default", (0.5, 1.0, 1.5, 2.0, 3.0, 4.0), 0.1, 4)


def bootstrap_coverage(mean, sd, n, studies, rng_seed):
    rng = np.random.default_rng(rng_seed)
    hit, half = 0, []
    for k in range(studies):
        st = designs.study(rng.normal(mean, sd, n), DEFAULT)
        # one run a seed at each bracket end is all refine.transition reads
        S = np.concatenate([st["lo"], st["hi"]])
        ratio = np.concatenate([np.ones(n), np.zeros(n)])
        seed = np.concatenate([np.arange(n)] * 2)
        keep = np.isfinite(S)
        t = refine.transition(S[keep], ratio[keep], seed[keep], 0.5, 400, 0.9, k)
        if np.isfinite(t["lo"]):
            hit += t["lo"] <= mean <= t["hi"]
            half.append((t["hi"] - t["lo"]) / 2)
    return {"coverage": hit / studies, "half_width": float(np.median(half))}


def sequential(mean, sd, target, max_seeds, studies, rng_seed):
    rng = np.random.default_rng(rng_seed)
    hit, ends = 0, []
    for _ in range(studies):
        chains = [designs.chain(x, DEFAULT) for x in rng.normal(mean, sd, 3)]
        while True:
            lo, hi = (np.array([c[k] for c in chains]) for k in ("lo", "hi"))
            S_range = (min(c["S_min"] for c in chains), max(c["S_max"] for c in chains))
            r = switch_mle.fit(lo, hi, 0.9, S_range)
            half = (r["hi"] - r["lo"]) / 2
            if (np.isfinite(half) and half <= target) or len(chains) >= max_seeds:
                break
            chains.append(designs.chain(rng.normal(mean, sd), DEFAULT))
        ends.append(len(chains))
        hit += bool(np.isfinite(r["lo"]) and r["lo"] <= mean <= r["hi"])
    return {"coverage": hit / studies, "seeds_median": float(np.median(ends)),
            "seeds_max": int(max(ends))}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--studies", type=int, default=2000)
    ap.add_argument("--mean", type=float, default=1.5)
    ap.add_argument("--sd", type=float, default=0.3)
    ap.add_argument("--target", type=float, default=0.1)
    ap.add_argument("--max-seeds", type=int, default=40)
    a = ap.parse_args()
    rows = []
    t0 = time.time()
    for n in (3, 5, 10, 20):
        m = designs.coverage(a.mean, a.sd, n, DEFAULT, a.studies, 0.9, rng_seed=n)
        b = bootstrap_coverage(a.mean, a.sd, n, a.studies // 2, rng_seed=n)
        rows.append({"seeds": n, "mle_coverage": m["coverage"], "mle_half_width": m["half_width"],
                     "bootstrap_coverage": b["coverage"],
                     "bootstrap_half_width": b["half_width"], "studies": a.studies,
                     "bootstrap_studies": a.studies // 2})
        print(f"{n:2d} seeds: MLE covers {m['coverage']:.3f} (half-width {m['half_width']:.3f}"
              f" d), bootstrap {b['coverage']:.3f} ({b['half_width']:.3f} d)", flush=True)
    s = sequential(a.mean, a.sd, a.target, a.max_seeds, a.studies // 4, rng_seed=99)
    rows.append({"rule": f"add seeds from 3 until the MLE half-width <= {a.target:g} d "
                 f"(at most {a.max_seeds})", "coverage": s["coverage"],
                 "seeds_median": s["seeds_median"], "seeds_max": s["seeds_max"],
                 "studies": a.studies // 4})
    print(f"sequential to +-{a.target:g} d: covers {s['coverage']:.3f}, median "
          f"{s['seeds_median']:g} seeds (max {s['seeds_max']})")
    for r in rows:
        r |= {"mean_d": a.mean, "sd_d": a.sd, "design": "default: start 0.5-4 d, bisection to "
              "0.1 d, 4 rounds", "level": 0.9}
    print(f"wrote {_output.write('coverage', rows)} ({time.time() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

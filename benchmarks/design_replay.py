"""Which spacing design buys an honest S_c interval for the fewest columns: replayed on the
committed lines.

Ground truth per line: the seeds' switch points of a committed line, N(m, s) with m and s
its censored-MLE fit at the refinement's gamma (critical_spacing.nc, S_c_mle_fixed_gamma:
the criterion the chains were bisected by). Each design (designs.Design) brackets
synthetic seeds as the refinement checkpoint would. A design placed around a pilot runs
as refine.design staircase does: its first 3 seeds on today's default design, their
censored-MLE S_c as the pilot, the other seeds around it; the pilot's columns count, and
its seeds enter the estimate.
Per design and line: the columns a seed costs, the seeds for a median MLE half-width of at
most ``--target`` d (predicted from 8 seeds as 1/sqrt(seeds), then checked by replay and
raised until met), the columns and CPU per S_c (CPU: the line's measured mean per column,
heights.nc), and the coverage at that seed count. Writes results/benchmarks/design_replay.json.

    python benchmarks/design_replay.py [--studies 100] [--target 0.1]
"""

from __future__ import annotations

import argparse
import time

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)
import numpy as np
import xarray as xr

from elastogranular import designs, switch_mle

MAX_SEEDS = 80
PILOT = 3  # pilot seeds of the designs placed around a pilot (refine.pilot_seeds)
DESIGNS = (
    designs.Design("today (default): 6 start spacings 0.5-4 d, bisection to 0.1 d",
                   (0.5, 1.0, 1.5, 2.0, 3.0, 4.0), 0.1, 4),
    designs.Design("today (paper): 5 start spacings 0.5-2.5 d, bisection to 0.15 d",
                   (0.5, 1.0, 1.5, 2.0, 2.5), 0.15, 3),
    designs.Design("3 around the pilot (+-0.5 d), bisection to 0.25 d",
                   (-0.5, 0.0, 0.5), 0.25, 4, around_pilot=True, expand=True),
    designs.Design("2 around the pilot (+-0.25 d), no bisection",
                   (-0.25, 0.25), 0.5, 4, around_pilot=True, expand=True),
    designs.Design("staircase from the pilot, 0.25 d steps (doubling)",
                   (0.0,), 0.25, 6, around_pilot=True, expand=True),
    # its steps at the spread of a narrow line's switches (0.11 d at mu 0.3): brackets of
    # 0.25 d there leave the switch points' spread unresolved and the interval short
    designs.Design("staircase from the pilot, 0.125 d steps (doubling)",
                   (0.0,), 0.125, 8, around_pilot=True, expand=True),
    designs.Design("coarse grid 0.5-2.5 d, no bisection", (0.5, 1.0, 1.5, 2.0, 2.5), 0.5, 0),
)
# committed lines to replay: (critical_spacing.nc, heights.nc, mu, B index)
LINES = (
    ("results/critical_spacing.nc", "results/heights.nc", 0.3, 0),
    ("results/critical_spacing.nc", "results/heights.nc", 0.55, 0),
    ("results/paper/critical_spacing.nc", "results/paper/heights.nc", 0.35, 0),
    ("results/paper/beta_he_sweep/critical_spacing.nc",
     "results/paper/beta_he_sweep/heights.nc", 0.35, 0),
    ("results/paper/beta_he_sweep/critical_spacing.nc",
     "results/paper/beta_he_sweep/heights.nc", 0.45, 2),
)


def replay(m, s, design, n, studies, rng):
    half, hit, cols = [], 0, []
    for _ in range(studies):
        xs = rng.normal(m, s, n)
        st = (designs.two_stage(xs, design, DESIGNS[0], PILOT) if design.around_pilot
              else designs.study(xs, design))
        r = switch_mle.fit(st["lo"], st["hi"], 0.9, st["S_range"])
        cols.append(st["n_runs"] / n)
        ok = np.isfinite(r["lo"])
        half.append((r["hi"] - r["lo"]) / 2 if ok else np.inf)
        hit += bool(ok and r["lo"] <= m <= r["hi"])
    return float(np.median(half)), hit / studies, float(np.mean(cols))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--studies", type=int, default=100)
    ap.add_argument("--target", type=float, default=0.1)
    a = ap.parse_args()
    rng = np.random.default_rng(0)
    rows, t0 = [], time.time()
    for crit_path, h_path, mu, j in LINES:
        c = xr.open_dataset(crit_path).sel(mu=mu).isel(B=j)
        h = xr.open_dataset(h_path).sel(mu=mu).isel(B=j)
        m, s = float(c["S_c_mle_fixed_gamma_over_d"]), float(c["S_c_mle_fixed_gamma_sigma_over_d"])
        cpu = float(np.nanmean(h["cpu_seconds"].values))
        line = f"{crit_path.split('/critical')[0]} mu {mu:g} B {float(c['B']):.3g} J"
        for d in DESIGNS:
            found = None
            # the half-width at 8 seeds, then the seeds 1/sqrt(n) predicts, checked (and
            # raised by a quarter until met, at most three times)
            half, cov, per_seed = replay(m, s, d, 8, a.studies, rng)
            n = 8 if half <= a.target else int(np.ceil(8 * (half / a.target) ** 2))
            for _ in range(4):
                if n > MAX_SEEDS:
                    break
                half, cov, per_seed = replay(m, s, d, n, a.studies, rng)
                if half <= a.target:
                    found = (n, half, cov, per_seed)
                    break
                n = int(np.ceil(n * 1.25))
            row = {"line": line, "switch_mean_d": m, "switch_sd_d": s, "design": d.name,
                   "target_half_width_d": a.target, "cpu_per_column_s": cpu}
            if found:
                n, half, cov, per_seed = found
                row |= {"seeds": n, "half_width_d": half, "coverage": cov,
                        "columns_per_seed": per_seed, "columns": n * per_seed,
                        "cpu_s": n * per_seed * cpu}
            else:
                row |= {"seeds": None, "columns_per_seed": per_seed}
            rows.append(row)
            print(f"{line} | {d.name}: " + (
                f"{row['seeds']} seeds, {row['columns']:.0f} columns, {row['cpu_s'] / 3600:.1f} "
                f"core-h (half-width {row['half_width_d']:.3f} d, covers {row['coverage']:.2f})"
                if found else f"not within {MAX_SEEDS} seeds"), flush=True)
    print(f"wrote {_output.write('design_replay', rows)} ({time.time() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

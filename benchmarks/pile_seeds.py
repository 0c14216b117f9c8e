"""Seeds the piles need for a +-1 degree angle of repose, fixed from a pilot's spread.

Reads repose.nc (the pile study), pools the seed-to-seed spread of the angle of repose
over the mu lines that have at least two piles (the pilot), and prints the seeds
designs.seeds_for gives for a 90 % t half-width of at most --target degrees at that
spread, and each line's t-interval now.

    python benchmarks/pile_seeds.py [--repose results/repose.nc] [--target 1.0]
"""

from __future__ import annotations

import argparse

import numpy as np
import xarray as xr
from scipy import stats

from elastogranular import designs


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repose", default="results/repose.nc")
    ap.add_argument("--target", type=float, default=1.0)
    a = ap.parse_args()
    r = xr.load_dataset(a.repose)
    ss, dof = 0.0, 0
    for mu in r["mu"].values:
        x = r["repose_angle"].sel(mu=mu).values
        x = x[np.isfinite(x)]
        if len(x) >= 2:
            ss += float(((x - x.mean()) ** 2).sum())
            dof += len(x) - 1
            h = stats.t.ppf(0.95, len(x) - 1) * x.std(ddof=1) / np.sqrt(len(x))
            print(f"mu = {mu:g}: {x.mean():.2f} +- {h:.2f} deg (90 %, {len(x)} piles: "
                  f"{', '.join(f'{v:.2f}' for v in x)})")
        else:
            print(f"mu = {mu:g}: {len(x)} pile(s) with a flank")
    sd = np.sqrt(ss / dof) if dof else np.nan
    n = designs.seeds_for(sd, a.target) if dof else None
    print(f"pooled seed-to-seed sd {sd:.2f} deg ({dof} degrees of freedom): {n} seeds for "
          f"+-{a.target:g} deg")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

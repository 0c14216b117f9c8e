"""Give every committed netCDF file the current metadata without touching a value.

The committed files predate the CF global attributes (Conventions, title, source,
references, history), the dimensionless S_i (its units were "d", which UDUNITS reads as
days) and the geometry attributes' units. Their runs are not in git, so they cannot be
remade; this rewrites each with those attributes and checks that every variable and
coordinate comes back equal (xarray's assert_equal: values, dims and coordinates).

    python benchmarks/restamp_committed.py [--check]   # --check: list, write nothing
"""

from __future__ import annotations

import argparse
import subprocess
from pathlib import Path

import xarray as xr

from elastogranular import cf, params, record

ROOT = Path(__file__).resolve().parents[1]


def committed() -> list[Path]:
    out = subprocess.run(["git", "ls-files", "*.nc"], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout.split()
    return [ROOT / f for f in out]


def restamped(ds: xr.Dataset) -> tuple[xr.Dataset, list[str]]:
    """``ds`` with S_i dimensionless and its geometry's units named; what changed."""
    out = ds.copy(deep=False)
    done = []
    if "S_i" in out.variables and out["S_i"].attrs.get("units") == "d":
        out["S_i"].attrs.update(units="1", long_name=cf.S_I_LONG_NAME)
        done.append("S_i units")
    for k in [a for a in out.attrs if a.startswith("geometry_") and not a.endswith("_units")]:
        key = k[len("geometry_"):]
        if f"{k}_units" not in out.attrs and key in params.PHYSICS:
            out.attrs[f"{k}_units"] = params.PHYSICS[key].units
            done.append(f"{k}_units")
    if out.attrs.get("Conventions") != cf.CONVENTIONS:
        done.append("CF globals")
    return out, done


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="list only")
    a = ap.parse_args()
    n = 0
    for path in committed():
        old = xr.load_dataset(path)
        new, done = restamped(old)
        if not done:
            continue
        n += 1
        print(f"{path.relative_to(ROOT)}: {', '.join(sorted(set(done)))}")
        if a.check:
            continue
        record.write(new, path)
        xr.testing.assert_equal(xr.load_dataset(path), old)  # every value as it was
    print(f"{n} files {'to restamp' if a.check else 'restamped, values unchanged'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

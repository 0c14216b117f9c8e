"""What a result was made with: package versions, the source commit, the Python.

Every run record and every dataset the workflow writes carries ``package_versions``
(JSON: the installed versions of the packages below) beside ``lammps_version`` and
``git_commit``, so a result names the software that made it.
"""

from __future__ import annotations

import platform
import subprocess
from functools import cache
from importlib import metadata
from pathlib import Path

PACKAGES = ("elastogranular", "lammps", "mpich", "numpy", "scipy", "pandas", "xarray",
            "netCDF4", "matplotlib", "pyyaml", "snakemake")


def version(dist: str) -> str:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "not installed"


@cache
def versions() -> dict[str, str]:
    """Installed version of each package in PACKAGES, and the Python's."""
    return {"python": platform.python_version(), **{p: version(p) for p in PACKAGES}}


def lammps_version() -> str:
    v = version("lammps")
    return "unknown" if v == "not installed" else v


@cache
def git_commit() -> str:
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "-C", str(here), "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True, timeout=5)
        return out.stdout.strip() if out.returncode == 0 else ""
    except (OSError, subprocess.SubprocessError):
        return ""


def attrs() -> dict[str, str]:
    """Provenance attributes for a dataset (JSON-encoded where not a string)."""
    import json

    return {"package_versions": json.dumps(versions(), sort_keys=True),
            "git_commit": git_commit(), "lammps_version": lammps_version()}

"""The CF global attributes every netCDF file of the study carries (CF-1.10, section 2.6).

``record.write`` stamps them on each file it writes: ``Conventions``, ``title`` (by the
file's name), ``source`` (this package and LAMMPS), ``references`` (the paper) and
``history``, to which each writer appends one line, so a file derived from another keeps
its parent's lines.
"""

from __future__ import annotations

import sys
from datetime import UTC, datetime
from pathlib import Path

import xarray as xr

from . import __version__, provenance

CONVENTIONS = "CF-1.10"
# S_i is stored in units of d as a dimensionless number (UDUNITS reads "d" as days)
S_I_LONG_NAME = "initial loop spacing in units of the grain diameter, S_i/d"
REFERENCES = ("A. Guerra and D. P. Holmes, Emergence of structure in columns of grains and "
              "elastic loops, Soft Matter 17, 7662-7669 (2021), doi:10.1039/D1SM00787D")
# the run record's; every dataset's title is its study kind's (kinds/, study_kinds.TITLES)
RECORD_TITLE = ("elastogranular run record: one LAMMPS run's parameters, measurements, "
                "time series, provenance and health")


def title(path: str | Path) -> str:
    from .study_kinds import TITLES  # the kinds import the datasets, which stamp with this

    name = Path(path).name
    if name == "record.nc":
        return RECORD_TITLE
    return TITLES.get(name, f"elastogranular dataset {name}")


def stamp(ds: xr.Dataset, path: str | Path) -> xr.Dataset:
    """``ds`` (a shallow copy) with the CF global attributes for a file at ``path``."""
    out = ds.copy(deep=False)
    out.attrs = dict(ds.attrs)
    now = datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    cmd = " ".join([Path(sys.argv[0]).name, *sys.argv[1:]]) if sys.argv else ""
    line = f"{now} elastogranular {__version__}: {cmd}".rstrip(": ")
    earlier = str(ds.attrs.get("history", "")).strip()
    out.attrs.update({
        "Conventions": CONVENTIONS,
        "title": title(path),
        "source": f"elastogranular {__version__}, LAMMPS {provenance.lammps_version()} "
                  "(pair_style granular, harmonic bonds, cosine angles)",
        "references": REFERENCES,
        "history": f"{earlier}\n{line}" if earlier else line,
    })
    return out

"""A study split into shards: one table (a TSV sheet), one row a shard.

A shard is a part of a study's runs that fits a session: one study block (``main``, the
config's grid, or a side study such as ``beta_he_sweep``), its mu (and B) lines and its
seeds, run into a results folder of its own. The sheet names every shard once, with its
planned and measured CPU seconds and its status; the merge of every ``merged`` shard is
the study (gather.merge, through the config's ``passes``). Pure: the sheet's text in,
config overlays out; common.smk applies them.

Columns (tab-separated, a header line; ``#`` lines are comments):
  shard          the shard's name: its results folder is ``<root>/<shard>``
  study          main | beta_he_sweep | rigid_rings
  mu             the mu lines [1], space-separated
  B              the B lines [J], space-separated (beta_he_sweep only; else empty)
  seeds          the seeds, space-separated (empty: the study block's own)
  more_seeds     seeds some of its lines add (the block's more_seeds, a YAML flow list
                 such as [{mu: [0.45], seeds: [7]}]; empty: none)
  snapshot       main shards: which of its runs the column snapshots draw, a YAML flow
                 map {mu: 0.45, seed: 4} (empty: its first mu, the config's seed); its
                 mu is also the pedestal's, which must lie in grid.mu
  planned_cpu_s  the CPU seconds it was planned at (empty: none recorded)
  measured_cpu_s the CPU seconds its committed heights.nc records (columns and pours;
                 empty: not run; tests/test_shards.py checks it against the file)
  status         merged (run, and in the study's merge) | planned (not run yet)
  note           why the shard exists
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np
import yaml

from .params import ParameterError

COLUMNS = ("shard", "study", "mu", "B", "seeds", "more_seeds", "snapshot", "planned_cpu_s",
           "measured_cpu_s", "status", "note")
STUDIES = ("main", "beta_he_sweep", "rigid_rings")
STATUS = ("merged", "planned")


def _numbers(text: str, kind=float) -> list:
    return [kind(x) for x in text.split()]


def _row(raw: dict, line: int) -> dict:
    where = f"shard sheet line {line} ({raw.get('shard') or '?'})"
    if raw["study"] not in STUDIES:
        raise ParameterError(f"{where}: study = {raw['study']!r}; allowed: "
                             f"{', '.join(STUDIES)}")
    if raw["status"] not in STATUS:
        raise ParameterError(f"{where}: status = {raw['status']!r}; allowed: "
                             f"{', '.join(STATUS)}")
    try:
        row = {"shard": raw["shard"], "study": raw["study"], "mu": _numbers(raw["mu"]),
               "B": _numbers(raw["B"]), "seeds": _numbers(raw["seeds"], int),
               "more_seeds": yaml.safe_load(raw["more_seeds"]) if raw["more_seeds"] else [],
               "snapshot": yaml.safe_load(raw["snapshot"]) if raw["snapshot"] else None,
               "planned_cpu_s": float(raw["planned_cpu_s"]) if raw["planned_cpu_s"] else None,
               "measured_cpu_s": (float(raw["measured_cpu_s"]) if raw["measured_cpu_s"]
                                  else None),
               "status": raw["status"], "note": raw["note"]}
    except (ValueError, yaml.YAMLError) as exc:
        raise ParameterError(f"{where}: {exc}") from None
    if not isinstance(row["more_seeds"], list) or not all(
            isinstance(m, dict) and m.get("seeds") for m in row["more_seeds"]):
        raise ParameterError(f"{where}: more_seeds = {raw['more_seeds']!r}; allowed: a list "
                             "of {mu: [...], seeds: [...]} maps")
    if row["snapshot"] is not None and (not isinstance(row["snapshot"], dict) or set(
            row["snapshot"]) - {"mu", "seed"} or row["snapshot"].get("mu", row["mu"][0])
            not in row["mu"]):
        raise ParameterError(f"{where}: snapshot = {raw['snapshot']!r}; allowed: {{mu: one "
                             "of the shard's mu, seed: a seed}}")
    if not row["shard"] or not row["mu"]:
        raise ParameterError(f"{where}: a shard needs a name and at least one mu")
    if bool(row["B"]) != (row["study"] == "beta_he_sweep"):
        raise ParameterError(f"{where}: B lines are given for beta_he_sweep shards only, "
                             "and always there")
    if row["snapshot"] is not None and row["study"] != "main":
        raise ParameterError(f"{where}: snapshot is for main shards only")
    return row


def read(text: str) -> list[dict]:
    """The sheet's rows, checked: the columns, each value's type and range, unique names."""
    body = "\n".join(ln for ln in text.splitlines() if ln.strip() and not ln.startswith("#"))
    reader = csv.DictReader(io.StringIO(body), delimiter="\t")
    if tuple(reader.fieldnames or ()) != COLUMNS:
        raise ParameterError(f"shard sheet columns {reader.fieldnames}; expected "
                             f"{', '.join(COLUMNS)} (tab-separated)")
    rows = [_row({k: (v or "").strip() for k, v in raw.items()}, k + 2)
            for k, raw in enumerate(reader)]
    names = [r["shard"] for r in rows]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ParameterError(f"shard sheet: shards named twice: {', '.join(dup)}")
    return rows


def find(rows: list[dict], name: str) -> dict:
    for r in rows:
        if r["shard"] == name:
            return r
    raise ParameterError(f"shard = {name!r} is not in the sheet (allowed: "
                         f"{', '.join(r['shard'] for r in rows)})")


def overlay(row: dict, root: str) -> dict:
    """The config one shard runs with, merged over the study's (config.deep_merge): its
    results folder, its block's lines and seeds, no more_seeds (the sheet's seeds are all
    it runs, unless it names its own), and, for the grid, the pedestal and snapshots at its
    snapshot mu (a pedestal's mu must lie in grid.mu; a shard runs no pedestal)."""
    out: dict = {"results_dir": f"{root.rstrip('/')}/{row['shard']}"}
    block: dict = {"mu": row["mu"]}
    if row["more_seeds"] or row["study"] != "rigid_rings":  # the rings keep their block's
        block["more_seeds"] = row["more_seeds"]
    if row["B"]:
        block["B"] = row["B"]
    if row["seeds"]:
        block["seeds"] = row["seeds"]
    if row["study"] == "main":
        out["grid"] = block
        snap = {"mu": row["mu"][0], **(row["snapshot"] or {})}
        out["scenes"] = {"pedestal": {"mu": [snap["mu"]]}}
        out["snapshots"] = snap
    else:
        out["scenes"] = {row["study"]: block}
    return out


def heights_file(folder: str, study: str) -> str:
    """A study's heights.nc in a results folder (a side study's in its own subfolder)."""
    folder = folder.rstrip("/")
    return f"{folder}/heights.nc" if study == "main" else f"{folder}/{study}/heights.nc"


def passes(rows: list[dict], root: str) -> dict[str, list[str]]:
    """The config's ``passes``: per study, the results folders of its merged shards."""
    out: dict[str, list[str]] = {}
    for r in rows:
        if r["status"] == "merged":
            out.setdefault(r["study"], []).append(f"{root.rstrip('/')}/{r['shard']}")
    return out


def select(cfg: dict) -> dict:
    """What a workflow config's shard keys ask for, as an overlay of the config: ``shard``
    (one shard's runs, into ``<results_dir>/passes/<shard>``) or ``merge_shards`` (the
    study as the merge of its merged shards: their ``passes``, no snapshots). The sheet is
    ``shard_sheet``, a path relative to the working directory."""
    if cfg.get("shard") and cfg.get("merge_shards"):
        raise ParameterError("shard and merge_shards: give one (a shard runs, a merge runs "
                             "nothing)")
    if not cfg.get("shard_sheet"):
        raise ParameterError("shard / merge_shards need shard_sheet: the sheet of shards "
                             "(e.g. config/paper_shards.tsv, set in config/paper.yaml)")
    rows = read(Path(cfg["shard_sheet"]).read_text())
    root = f"{str(cfg['results_dir']).rstrip('/')}/passes"
    if cfg.get("shard"):
        return overlay(find(rows, str(cfg["shard"])), root)
    return {"passes": passes(rows, root), "snapshots": None}


def cost(heights) -> tuple[int, float, float]:
    """(columns run, their CPU seconds, the pours' CPU seconds) of a shard's heights.nc or
    a part of it; each pour counted once (it is shared by every spacing of a (mu, B,
    seed))."""
    cpu = heights["cpu_seconds"].values
    pours = heights["pour_cpu_seconds"].max("S_i").values
    return int(np.isfinite(cpu).sum()), float(np.nansum(cpu)), float(np.nansum(pours))


def measured_cpu_s(heights) -> float:
    """The CPU seconds a shard's heights.nc records: its columns' and its pours'."""
    _, cpu, pours = cost(heights)
    return cpu + pours

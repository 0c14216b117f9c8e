"""The docs' generated blocks: each (page, mark) of docs/ and the function that writes it
from committed files. ``elastogranular docs`` rewrites them all; a test checks that the
committed pages hold what the files give, so a quoted number cannot drift from its file.

Pure functions of datasets and text, except ``blocks``, which reads the committed files.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import xarray as xr

from . import markers, shards
from .reading_report import _cell, _gamma, _old


def _g(x: float) -> str:
    return f"{x:.3g}"


def _brackets(c, p: str) -> str:
    """Each seed's switch bracket of reading ``p`` ('< a' or '> b' where censored)."""
    lo, hi = c[f"{p}_seed_lo_over_d"].values, c[f"{p}_seed_hi_over_d"].values
    out = []
    for a, b in zip(lo, hi, strict=True):
        if np.isnan(a) and np.isnan(b):
            continue  # seed not run on this line
        out.append(f"< {_g(b)}" if np.isnan(a) else f"> {_g(a)}" if np.isnan(b)
                   else f"{_g(a)}–{_g(b)}")
    return ", ".join(out)


def _theory(c) -> str:
    th = float(c["theory_S_c_over_d"])
    out = f"theory {th:.2f} d ({c['theory_branch'].values} branch) at α = arctan μ"
    if "theory_S_c_at_alpha_measured_over_d" in c:
        tm = float(c["theory_S_c_at_alpha_measured_over_d"])
        if np.isfinite(tm):
            out += (f", {tm:.2f} d at the measured α = {float(c['alpha_measured']):.1f}° "
                    f"({int(c['alpha_measured_n_piles'])} piles)")
    return out


def line_findings(crit: xr.Dataset) -> str:
    """One bullet per (mu, B) line of a critical_spacing.nc: S_c by escape, by height at
    the line's gamma and at the fixed gamma, the earlier estimates, each seed's bracket
    and the theory."""
    rows = []
    for mu in crit["mu"].values:
        for B in crit["B"].values:
            c = crit.sel(mu=mu, B=B)
            n = int(c["n_seeds"])
            if n == 0:
                continue
            rows.append(
                f"- **μ = {mu:g}, B = {B:.3g} J** ({n} seeds): by escape "
                f"{_cell(c, 'S_c_escape')} d (seeds switch at "
                f"{_brackets(c, 'S_c_escape')} d); by height at the line's γ = {_gamma(c)}: "
                f"{_cell(c, 'S_c_mle')} d; at the fixed γ: "
                f"{_cell(c, 'S_c_mle_fixed_gamma')} d. Earlier estimates: the transition "
                f"{_old(c)} d (percentile bootstrap), Appendix A "
                f"{_appendix(c)} d. {_theory(c).capitalize()}.")
    return "\n".join(rows) + "\n"


def _appendix(c) -> str:
    b = str(c["S_c_bound"].values)
    if b:
        return f"{b} {float(c['S_c_bound_over_d']):.2f}"
    v = float(c["S_c_over_d"])
    if not np.isfinite(v):
        return "n/a"
    return f"{v:.2f} [{float(c['S_c_over_d_boot_lo']):.2f}, {float(c['S_c_over_d_boot_hi']):.2f}]"


def _lines(r: dict) -> str:
    mu = ", ".join(f"{m:g}" for m in r["mu"]) or "all"
    B = f"; B {', '.join(f'{b:g}' for b in r['B'])} J" if r["B"] else ""
    return f"μ {mu}{B}"


def _seeds(r: dict) -> str:
    s = r["seeds"] or [x for e in r["more_seeds"] for x in e["seeds"]]
    if not s:
        return "the block's"
    s = sorted(set(s))
    if s == list(range(s[0], s[-1] + 1)) and len(s) > 2:
        return f"{s[0]}–{s[-1]}"
    return ", ".join(str(x) for x in s)


def shard_table(rows: list[dict], heights: dict[str, xr.Dataset]) -> str:
    """The shard sheet as run: each shard's study, lines, seeds, status, the columns and
    CPU its committed heights.nc holds, and the CPU it was planned at."""
    out = ["| shard | study | lines | seeds | status | columns | CPU-h measured | CPU-h planned |",
           "|---|---|---|---|---|---|---|---|"]
    total = [0, 0.0]
    for r in rows:
        h = heights.get(r["shard"])
        if h is not None:
            n, cpu, pours = shards.cost(h)
            total[0] += n
            total[1] += cpu + pours
            ran = f"{n} | {(cpu + pours) / 3600:.2f}"
        else:
            ran = "– | –"
        plan = f"{r['planned_cpu_s'] / 3600:.2f}" if r["planned_cpu_s"] else "–"
        out.append(f"| `{r['shard']}` | {r['study']} | {_lines(r)} | {_seeds(r)} | "
                   f"{r['status']} | {ran} | {plan} |")
    out.append(f"| all | | | | | {total[0]} | {total[1] / 3600:.2f} | |")
    return "\n".join(out) + "\n"


def _file(root: Path, name: str) -> Callable[[], str]:
    return lambda: (root / name).read_text()


def _critical(root: Path, name: str) -> Callable[[], str]:
    return lambda: line_findings(xr.load_dataset(root / name))


def _shards(root: Path) -> str:
    rows = shards.read((root / "config/paper_shards.tsv").read_text())
    heights = {}
    for r in rows:
        f = root / shards.heights_file(f"results/paper/passes/{r['shard']}", r["study"])
        if f.exists():
            heights[r["shard"]] = xr.load_dataset(f)
    return shard_table(rows, heights)


def blocks(root: str | Path) -> dict[tuple[str, str], Callable[[], str]]:
    """(page below docs/, mark) -> what writes its block, from the files below ``root``."""
    root = Path(root)
    return {
        ("critical_spacing.md", "critical-spacing-table"):
            _file(root, "results/critical_spacing_table.md"),
        ("critical_spacing.md", "critical-spacing-lines"):
            _critical(root, "results/critical_spacing.nc"),
        ("paper_study.md", "paper-study-table"):
            _file(root, "results/paper/critical_spacing_table.md"),
        ("paper_study.md", "paper-study-lines"):
            _critical(root, "results/paper/critical_spacing.nc"),
        ("paper_study.md", "paper-shards-table"): lambda: _shards(root),
        ("paper_study.md", "s-c-map-table"): _file(root, "results/paper/s_c_map_table.md"),
        ("compression.md", "compression-table"): _file(root, "results/compression_table.md"),
        ("numerics_and_cost.md", "accuracy-cost-table"):
            _file(root, "results/accuracy_cost_table.md"),
    }


def render(root: str | Path) -> dict[str, str]:
    """Every docs page with its generated blocks rewritten: page -> its new text."""
    root = Path(root)
    pages: dict[str, str] = {}
    for (page, mark), write in blocks(root).items():
        text = pages.get(page) or (root / "docs" / page).read_text()
        pages[page] = markers.splice(text, write(), mark)
    return pages

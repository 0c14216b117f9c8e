"""The docs' generated blocks: each (page, mark) of docs/ and the function that writes it
from committed files. ``elastogranular docs`` rewrites them all; a test checks that the
committed pages hold what the files give, so a quoted number cannot drift from its file.
The functions that write them are pure (findings.py, findings_side.py); this module reads
the files.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import xarray as xr

from . import findings_helix, findings_pedestal, markers, reading_report, shards
from .findings import (
    b_pairs_table,
    cost_table,
    density_table,
    line_findings,
    loop_bending_table,
    rest_check_table,
    ring_line,
    shard_table,
)
from .findings_lift import (
    fate_summary,
    paired_coverage_table,
    profile_table,
    protocol_columns,
    protocol_cost_estimate,
    protocol_summary,
    s_c_table,
    study_budget,
)
from .findings_side import (
    accuracy_brackets,
    compression_summary,
    effects_cost_table,
    light_grains_table,
    rate_check_table,
    repose_table,
    shared_pour_table,
    study_cost_line,
)


def _nc(root: Path, name: str) -> xr.Dataset:
    return xr.load_dataset(root / name)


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


def _bench(root: Path, name: str) -> dict:
    return json.loads((root / "results/benchmarks" / f"{name}.json").read_text())[0]


def _has_bench(root: Path, name: str) -> bool:
    return (root / "results/benchmarks" / f"{name}.json").is_file()


def blocks(root: str | Path) -> dict[tuple[str, str], Callable[[], str]]:
    """(page below docs/, mark) -> what writes its block, from the files below ``root``."""
    root = Path(root)
    return {
        ("method.md", "effects-cost-table"): lambda: effects_cost_table(
            json.loads((root / "results/benchmarks/effects_cost.json").read_text())),
        ("method.md", "repose-table"): lambda: repose_table(_nc(root, "results/repose.nc")),
        ("method.md", "default-loop-bending-table"): lambda: loop_bending_table(
            _nc(root, "results/loop_bending.nc")),
        ("critical_spacing.md", "critical-spacing-table"):
            _file(root, "results/critical_spacing_table.md"),
        ("critical_spacing.md", "critical-spacing-lines"):
            _critical(root, "results/critical_spacing.nc"),
        ("critical_spacing.md", "default-cost-line"): lambda: study_cost_line(
            _nc(root, "results/heights.nc")),
        ("critical_spacing.md", "shared-pour-table"): lambda: shared_pour_table(
            json.loads((root / "results/benchmarks/shared_pour.json").read_text())[0]),
        ("paper_study.md", "paper-study-table"):
            _file(root, "results/paper/critical_spacing_table.md"),
        ("paper_study.md", "paper-study-lines"):
            _critical(root, "results/paper/critical_spacing.nc"),
        ("paper_study.md", "paper-shards-table"): lambda: _shards(root),
        ("paper_study.md", "s-c-map-table"): _file(root, "results/paper/s_c_map_table.md"),
        ("paper_study.md", "sweep-repose-table"): lambda: repose_table(
            _nc(root, "results/paper/beta_he_sweep/repose.nc")),
        ("paper_study.md", "s-c-map-lines"):
            _critical(root, "results/paper/beta_he_sweep/critical_spacing.nc"),
        ("paper_study.md", "paper-cost-table"): lambda: cost_table(
            json.loads((root / "results/benchmarks/paper_cost.json").read_text())),
        ("paper_study.md", "rest-check-table"): lambda: rest_check_table(
            {name: _nc(root, f"results/paper/{name}/heights.nc")
             for name in ("settle_check", "instant_removal")},
            _nc(root, "results/paper/loose_rest/heights.nc")),
        ("paper_study.md", "b-pairs-table"): lambda: b_pairs_table(
            _nc(root, "results/paper/beta_he_sweep/critical_spacing.nc")),
        ("paper_study.md", "density-table"): lambda: density_table(
            _nc(root, "results/paper/critical_spacing.nc"),
            _nc(root, "results/paper/beta_he_sweep/critical_spacing.nc")),
        ("paper_study.md", "loop-bending-table"): lambda: loop_bending_table(
            _nc(root, "results/paper/loop_bending.nc")),
        ("paper_study.md", "ring-line"): lambda: ring_line(
            _nc(root, "results/paper/ring_compression.nc")),
        ("compression.md", "compression-table"): _file(root, "results/compression_table.md"),
        ("compression.md", "compression-summary"): lambda: compression_summary(
            _nc(root, "results/compression.nc")),
        ("compression.md", "compression-rate-table"): lambda: rate_check_table(
            _nc(root, "results/compression_rate_check/compression.nc"),
            _nc(root, "results/compression.nc")),
        ("numerics_and_cost.md", "light-grains-table"): lambda: light_grains_table(
            json.loads((root / "results/benchmarks/light_grains.json").read_text())),
        ("numerics_and_cost.md", "accuracy-brackets"): lambda: accuracy_brackets(
            _nc(root, "results/accuracy_cost.nc")),
        ("numerics_and_cost.md", "accuracy-cost-table"):
            _file(root, "results/accuracy_cost_table.md"),
        ("numerics_and_cost.md", "lift-protocols-table"): lambda: protocol_summary(
            _bench(root, "lift_protocols")),
        ("numerics_and_cost.md", "lift-protocols-columns"): lambda: protocol_columns(
            _bench(root, "lift_protocols")),
        ("numerics_and_cost.md", "lift-protocols-s-c"): lambda: s_c_table(
            [(title, _bench(root, n)) for n, title in LIFT_LINES.items()
             if _has_bench(root, n)]),
        ("numerics_and_cost.md", "lift-protocols-lines"): lambda: "\n".join(
            f"{title}:\n\n{protocol_summary(_bench(root, n))}" if _has_bench(root, n)
            else f"{title}: not run yet (results/benchmarks/{n}.json).\n"
            for n, title in LIFT_LINES.items() if n != "lift_protocols"),
        ("numerics_and_cost.md", "paired-coverage-table"): lambda: paired_coverage_table(
            json.loads((root / "results/benchmarks/paired_coverage.json").read_text())),
        ("numerics_and_cost.md", "protocol-cost-estimate"): lambda: protocol_cost_estimate(
            sum(shards.cost(_nc(root, "results/heights.nc"))[1:]) / 3600,
            sum(r.get("est_core_hours", 0.0) for r in json.loads(
                (root / "results/benchmarks/paper_cost.json").read_text())),
            _bench(root, "lift_protocols"),
            protocols=("qs1", "qs1ke3e-07", "qs1ke1e-06", "qs1v0.5", "qs0.5v0.5",
                       "qs1v0.5+fate", "authors"),
            others=[(title, _bench(root, n)) for n, title in LIFT_LINES.items()
                    if n != "lift_protocols" and _has_bench(root, n)]),
        ("numerics_and_cost.md", "study-budget-table"): lambda: study_budget(
            json.loads((root / "results/benchmarks/design_replay.json").read_text()),
            _lift_ratios(root)),
        ("numerics_and_cost.md", "fate-stop-table"): lambda: "\n".join(
            fate_summary(_bench(root, n)) for n in ("fate_stop_lift", "fate_stop_qs")),
        ("numerics_and_cost.md", "column-profile-table"): lambda: profile_table(
            _bench(root, "column_profile")),
        ("adaptable_forms.md", "tall-columns-table"): lambda: _tall(root, "results"),
        ("adaptable_forms.md", "tall-columns-runs"): lambda: _tall_runs(root, "results"),
        ("adaptable_forms.md", "tall-columns-lift-check"): lambda: _tall_check(root),
        ("adaptable_forms.md", "tall-columns-table-paper"): lambda: _tall(root, "results/paper"),
        ("adaptable_forms.md", "tall-columns-runs-paper"): lambda: _tall_runs(
            root, "results/paper"),
        ("adaptable_forms.md", "helix-table"): lambda: findings_helix.helix_table(
            _nc(root, "results/critical_spacing.nc"),
            _nc(root, "results/helix/critical_spacing.nc")),
        ("adaptable_forms.md", "helix-torsion-table"): lambda: findings_helix.torsion_table(
            _bench(root, "helix_torsion")),
        ("adaptable_forms.md", "helix-uncoil-table"): lambda: findings_helix.uncoil_table(
            _nc(root, "results/helix_uncoil.nc")),
        ("adaptable_forms.md", "helix-compression-torsion-table"): lambda: (
            findings_helix.compression_torsion_table(_bench(root, "helix_compression"))),
        ("adaptable_forms.md", "helix-compression-table"): lambda: (
            findings_helix.compression_table(
                _nc(root, "results/compression_helix/compression.nc"),
                _nc(root, "results/critical_spacing.nc"))),
    }


def _tall(root: Path, study: str) -> str:
    """The tall columns' S_f against S_c, per line (findings_pedestal.table)."""
    return findings_pedestal.table(findings_pedestal.lines(
        _nc(root, f"{study}/pedestal.nc"), _nc(root, f"{study}/critical_spacing.nc")))


def _tall_runs(root: Path, study: str) -> str:
    return findings_pedestal.runs_table(_nc(root, f"{study}/pedestal.nc"))


def _tall_check(root: Path) -> str:
    """The tall columns lifted at the paper's 20 mm/s against the study's lift, paired
    on the same pours (once that check has run)."""
    if not (root / "results/pedestal_lift_check/pedestal.nc").is_file():
        return ("Not run yet (results/pedestal_lift_check/pedestal.nc, from "
                "config/pedestal_lift_check.yaml).\n")
    return findings_pedestal.paired_table(
        _nc(root, "results/pedestal_lift_check/pedestal.nc"), _nc(root, "results/pedestal.nc"),
        _nc(root, "results/critical_spacing.nc"))


# benchmarks/lift_protocols.py's files, one a line, and what each line is
LIFT_LINES = {"lift_protocols": "μ = 0.3, the default regime",
              "lift_protocols_mu0.55": "μ = 0.55, the default regime",
              "lift_protocols_glass": "μ = 0.55, glass grains, B × 0.1 (the β_he sweep's "
                                      "softest loops)",
              "lift_protocols_mu0.55_holds": "μ = 0.55, the default regime, the staged lift "
                                             "with looser holds (its 0.2 m/s lift rerun "
                                             "beside them; 20 mm/s and qs1 carried)",
              "lift_protocols_mu0.55_fast": "μ = 0.55, the default regime, the staged lift "
                                            "with fast steps (its 0.2 m/s lift rerun beside "
                                            "them; 20 mm/s and qs1ke1e-06 carried)",
              "lift_protocols_mu0.3_fast": "μ = 0.3, the default regime, the staged lift with "
                                           "fast steps (its 0.2 m/s lift rerun beside them; "
                                           "20 mm/s carried)"}


def _lift_ratios(root: Path, protocols=("lift0.2", "qs1", "qs1v0.5", "authors")) -> dict:
    """{mu: (the mu it was measured on, {protocol: CPU / 0.2 m/s lift's})} for the default
    study's lines, from each line's lift-protocol benchmarks (the fast steps' from their
    own, where run), else the mu = 0.3 line's."""
    def of(*names):
        by = {s["protocol"]: s.get("cpu_ratio_to_lift0.2") for n in names
              if _has_bench(root, n) for s in _bench(root, n)["summary"]
              if s.get("cpu_ratio_to_lift0.2") is not None}
        return {p: by[p] for p in protocols if p in by}

    base = ("0.3", of("lift_protocols", "lift_protocols_mu0.3_fast"))
    own = {"0.55": ("lift_protocols_mu0.55", "lift_protocols_mu0.55_fast")}
    return {"0.3": base, **{mu: (mu, of(*n)) if _has_bench(root, n[0]) else base
                            for mu, n in own.items()}}


# Pages generated whole: page -> what writes it from the files below the root.
WHOLE_PAGES: dict[str, Callable[[Path], str]] = {"s_c_reading.md": reading_report.from_files}


def render(root: str | Path) -> dict[str, str]:
    """Every docs page with its generated blocks rewritten, and the pages generated whole:
    page -> its new text."""
    root = Path(root)
    pages: dict[str, str] = {}
    for (page, mark), write in blocks(root).items():
        text = pages.get(page) or (root / "docs" / page).read_text()
        pages[page] = markers.splice(text, write(), mark)
    for page, write in WHOLE_PAGES.items():
        pages[page] = write(root)
    return pages

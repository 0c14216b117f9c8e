"""Command line: what the workflow rules call, and what a user runs by hand. The parser
and the error handling live here; the commands in cli_run (a run, the theory, the
parameter table) and cli_analyse (everything that reads records and datasets).

  elastogranular run --mu 0.4 --B 0.166 --S-i 1.2 --seed 1 --out DIR [--config FILE]
  elastogranular run --scene pile --mu 0.3 --seed 1 --out DIR
  elastogranular run --scene ring_compression --B 0.166 --out DIR
  elastogranular run --scene pour --mu 0.4 --seed 1 --out POUR    (a shared pour)
  elastogranular run --mu 0.4 --B 0.166 --S-i 1.2 --seed 1 --pour POUR/record.nc --out DIR
  elastogranular run --state-point DIR/state_point.json [--pour P] --out DIR   (workflow)
  elastogranular theory --mu 0.3 --B 0.166
  elastogranular gather --records LIST --out heights.nc    (LIST: record paths, one a line)
  elastogranular fit --heights heights.nc --out critical_spacing.nc [--gamma 0.9]
  elastogranular table --critical critical_spacing.nc --heights heights.nc --out TABLE.md
  elastogranular refine --config-json CFG --round K [--previous STATE] --results DIR --out S
  elastogranular plot {heights_vs_spacings,critical_vs_alpha,sim_vs_theory,...} ...
  elastogranular collect {repose,ring,pedestal,loop_bending,compression} --records LIST
                 --out FILE
  elastogranular accuracy collect --config-json CFG --records LIST --refine STATE
                                  --out accuracy_cost.nc
  elastogranular accuracy partial --config-json CFG --results DIR --out accuracy_cost.nc
  elastogranular accuracy table --data accuracy_cost.nc --out TABLE.md
  elastogranular splice --table results/accuracy_cost_table.md --into docs/numerics_and_cost.md
  elastogranular schema           (JSON schema of scene/numerics, from params.py)

S_i is in units of the grain diameter d everywhere (CLI, config, records, heights.nc).
"""

from __future__ import annotations

import argparse
import json
import signal
import sys

from . import __version__, cli_analyse, cli_run, params, presets
from .study_kinds import COLLECTORS


def _sigterm(signum, frame):  # turn SIGTERM (e.g. from snakemake) into a clean interrupt
    raise KeyboardInterrupt


def _bounded(kind, lo=None, hi=None, lo_open=False, hi_open=False):
    """An argparse type: ``kind`` within [lo, hi] (open where said), or a clear error."""
    def check(text):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a {kind.__name__}") from None
        bad = ((lo is not None and (v <= lo if lo_open else v < lo))
               or (hi is not None and (v >= hi if hi_open else v > hi)))
        if bad:
            rng = (f"{'(' if lo_open else '['}{'-inf' if lo is None else lo}, "
                   f"{'inf' if hi is None else hi}{')' if hi_open else ']'}")
            raise argparse.ArgumentTypeError(f"{text} is outside {rng}")
        return v
    check.__name__ = kind.__name__
    return check


POSITIVE_INT = _bounded(int, 1)
FRACTION = _bounded(float, 0, 1, lo_open=True, hi_open=True)


class _Help(argparse.ArgumentDefaultsHelpFormatter, argparse.RawDescriptionHelpFormatter):
    """Help that shows each option's default and keeps the description's lines."""


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="elastogranular", description=__doc__,
                                 formatter_class=_Help)
    ap.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = ap.add_subparsers(dest="cmd", required=True)
    _add = sub.add_parser
    sub.add_parser = lambda *x, **k: _add(*x, formatter_class=_Help, **k)
    _run_commands(sub)
    _analysis_commands(sub)
    _study_commands(sub)
    return ap


def _run_commands(sub) -> None:
    """run, theory, params, schema: what a user runs by hand."""
    r = sub.add_parser("run", help="simulate one scene and write DIR/record.nc")
    r.add_argument("--scene", choices=params.SCENES, default="column",
                   help="column (default), rigid_rings, pedestal, pile, ring_compression")
    r.add_argument("--mu", type=float, help="sliding friction mu_s (column, rigid_rings, "
                   "pedestal, pile)")
    r.add_argument("--B", type=float, help="loop bending coefficient [J] (column, pedestal, "
                   "ring_compression)")
    r.add_argument("--S-i", dest="S_i", type=float,
                   help="initial loop spacing in units of d (column, rigid_rings, pedestal)")
    r.add_argument("--seed", type=int, help="packing seed (every scene with grains)")
    r.add_argument("--out", required=True, help="output directory of the run")
    r.add_argument("--config", help="YAML with preset:, scene: and numerics: blocks")
    r.add_argument("--config-json", help="the same blocks as a JSON string")
    r.add_argument("--state-point", help="a planned run's state_point.json (what the workflow "
                   "passes): the run resolved and validated, nothing else given")
    r.add_argument("--preset", choices=sorted(presets.PRESETS))
    r.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override any parameter (repeatable)")
    r.add_argument("--pour", help="the pour record.nc to start from (shared_pour; without "
                   "it the run pours into OUT/pour first)")
    r.add_argument("--ranks", type=POSITIVE_INT, default=1, help="MPI ranks")
    r.add_argument("--threads", type=POSITIVE_INT, default=1, help="OpenMP threads per rank")
    r.add_argument("--timeout", type=_bounded(float, 0, lo_open=True), default=None,
                   help="wall-time limit [s]")
    r.add_argument("--strict", action="store_true", help="exit 3 if the run failed")
    r.set_defaults(func=cli_run.cmd_run)
    t = sub.add_parser("theory", help="the paper's reduced-order S_c/d")
    t.add_argument("--mu", type=float, required=True)
    t.add_argument("--B", type=float, required=True, help="[J]")
    for k, hlp in (("rho", "grain density [kg m-3]"), ("g", "[m s-2]"), ("H", "column height [m]"),
                   ("R", "column radius [m]"), ("h", "loop thickness [m]")):
        t.add_argument(f"--{k}", type=float, help=hlp)
    t.set_defaults(func=cli_run.cmd_theory)
    pt = sub.add_parser("params", help="print the parameter table (markdown)")
    pt.set_defaults(func=cli_run.cmd_params)
    s = sub.add_parser("schema", help="print the JSON schema of scene/numerics keys")
    s.add_argument("--workflow", action="store_true",
                   help="print the whole workflow config's schema instead: the shared blocks "
                   "(workflow/schemas/config.schema.yaml) with every study kind's block, as "
                   "YAML (what the workflow validates against)")
    s.set_defaults(func=cli_run.cmd_schema)


def _analysis_commands(sub) -> None:
    """gather, merge, fit, the reading report and the tables."""
    g = sub.add_parser("gather", help="run records -> heights.nc")
    g.add_argument("--records", required=True,
                   help="a file listing the run records, one path per line")
    g.add_argument("--config-json", help="the study config as JSON (provenance)")
    g.add_argument("--refine", help="the last refinement round's state (JSON), if refined")
    g.add_argument("--out", required=True)
    g.set_defaults(func=cli_analyse.cmd_gather)
    mg = sub.add_parser("merge", help="several passes' heights.nc -> one heights.nc")
    mg.add_argument("--heights", required=True, nargs="+", help="each pass's heights.nc")
    mg.add_argument("--out", required=True)
    mg.set_defaults(func=cli_analyse.cmd_merge)
    f = sub.add_parser("fit", help="heights.nc -> critical_spacing.nc")
    f.add_argument("--heights", required=True)
    f.add_argument("--out", required=True)
    f.add_argument("--gamma", type=FRACTION, default=0.9, help="the fixed gamma")
    f.add_argument("--min-points", type=_bounded(int, 2), default=3,
                   help="collapsed points an Appendix-A fit needs")
    f.add_argument("--n-boot", type=POSITIVE_INT, default=400,
                   help="bootstrap resamples of the transition and Appendix-A intervals")
    f.add_argument("--level", type=FRACTION, default=0.9, help="confidence level of intervals")
    f.add_argument("--gamma-rule", choices=("plateau", "fixed"), default="plateau",
                   help="each line's gamma: the paper's rule from its plateau, or --gamma")
    f.add_argument("--gamma-quantile", type=FRACTION, default=0.1,
                   help="plateau gamma: this quantile of the plateau's H_f/H_i")
    f.add_argument("--plateau-fraction", type=_bounded(float, 0, 1, lo_open=True), default=0.6,
                   help="plateau: columns at S_i <= this x the escape S_c")
    f.add_argument("--keep", type=FRACTION, default=0.9,
                   help="escape criterion: a column stands while it keeps this fraction of "
                        "its grains on its footprint")
    f.add_argument("--repose", help="the pile study's repose.nc (same grains): adds the "
                   "measured alpha and the theory at it")
    f.set_defaults(func=cli_analyse.cmd_fit)
    rr = sub.add_parser("reading-report", help="the committed critical_spacing.nc files and "
                        "the coverage and design-replay benchmarks -> docs/s_c_reading.md")
    rr.add_argument("--root", default=".", help="the repository root (results/ below it)")
    rr.add_argument("--out", default="docs/s_c_reading.md")
    rr.set_defaults(func=cli_analyse.cmd_reading_report)
    tb = sub.add_parser("table", help="critical_spacing.nc -> the S_c table of "
                        "docs/critical_spacing.md (markdown)")
    tb.add_argument("--critical", required=True, nargs="+")
    tb.add_argument("--heights", required=True, nargs="+")
    tb.add_argument("--map", action="store_true", help="the S_c map table over (mu, B, "
                    "rho_g), with 1/beta_he and the difference from the theory (default "
                    "with more than one --critical)")
    tb.add_argument("--out", required=True)
    tb.set_defaults(func=cli_analyse.cmd_table)
    ct = sub.add_parser("compression-table", help="compression.nc -> the "
                        "compression table of docs/compression.md (markdown)")
    ct.add_argument("--data", required=True, help="compression.nc")
    ct.add_argument("--critical", required=True, help="the main study's critical_spacing.nc")
    ct.add_argument("--out", required=True)
    ct.set_defaults(func=cli_analyse.cmd_compression_table)



def _study_commands(sub) -> None:
    """refinement rounds, figures, side studies, the accuracy study, splice."""
    rf = sub.add_parser("refine", help="one refinement round: runs so far -> the next round")
    rf.add_argument("--study", default="main", help="the refined study: main, a refined "
                    "side study (study_kinds.REFINED_SIDE) or accuracy_cost (default: main)")
    rf.add_argument("--config-json", required=True, help="grid, preset, scene, numerics, run, "
                    "fit and refine blocks as JSON")
    rf.add_argument("--round", type=int, required=True, help="this round (0: the start grid)")
    rf.add_argument("--previous", help="the state of the previous round (round >= 1)")
    rf.add_argument("--results", required=True, help="the results folder the runs live in")
    rf.add_argument("--out", required=True, help="this round's state (JSON)")
    rf.set_defaults(func=cli_analyse.cmd_refine)

    pl = sub.add_parser("plot", help="render one figure (PNG and PDF)")
    pl.add_argument("figure")
    pl.add_argument("--heights")
    pl.add_argument("--critical")
    pl.add_argument("--data", help="a side study's netCDF (ring, repose, pedestal)")
    pl.add_argument("--rigid", help="critical_spacing.nc of the rigid-ring study")
    pl.add_argument("--sweep", help="critical_spacing.nc of the beta_he sweep")
    pl.add_argument("--helix", help="critical_spacing.nc of the helix study")
    pl.add_argument("--records", help="comma-separated run records (column_snapshots)")
    pl.add_argument("--renderer", choices=("auto", "ovito", "matplotlib"),
                    help="column_snapshots renderer (default auto: OVITO if installed)")
    pl.add_argument("--out", required=True, help="output path without extension")
    pl.add_argument("--style", help="JSON style options")
    pl.set_defaults(func=cli_analyse.cmd_plot)
    co = sub.add_parser("collect", help="side-study records -> one netCDF")
    co.add_argument("study", choices=tuple(COLLECTORS))
    co.add_argument("--records", required=True,
                    help="a file listing the run records, one path per line")
    co.add_argument("--config-json", help="the study config as JSON (provenance)")
    co.add_argument("--out", required=True)
    co.set_defaults(func=cli_analyse.cmd_collect)
    ac = sub.add_parser("accuracy", help="accuracy-cost study: score its runs, write its table")
    ac.add_argument("action", choices=("collect", "partial", "table"))
    ac.add_argument("--config-json", help="collect: {study, gamma, n_boot, level} as JSON")
    ac.add_argument("--records", help="collect: a file listing the run records")
    ac.add_argument("--refine", help="collect: the study's last refinement state (JSON)")
    ac.add_argument("--partial", action="store_true", help="collect: a study still under way "
                    "(--refine names its latest state; the records that exist of its runs)")
    ac.add_argument("--results", help="partial: the results folder (the rounds are replayed "
                    "over the records that exist there)")
    ac.add_argument("--data", help="table: accuracy_cost.nc")
    ac.add_argument("--out", required=True)
    ac.set_defaults(func=cli_analyse.cmd_accuracy)
    sp = sub.add_parser("splice", help="put a generated table between a markdown file's "
                        "markers (docs/numerics_and_cost.md's accuracy-cost-table)")
    sp.add_argument("--table", required=True, help="e.g. results/accuracy_cost_table.md")
    sp.add_argument("--into", "--readme", dest="into", default="docs/numerics_and_cost.md",
                    help="the markdown file holding the markers")
    sp.add_argument("--mark", default="accuracy-cost-table")
    sp.set_defaults(func=cli_analyse.cmd_splice)
    dc = sub.add_parser("docs", help="rewrite every generated block of docs/ from the "
                        "committed files (docs_blocks.blocks), or check that they are current")
    dc.add_argument("--root", default=".", help="the repository's top folder")
    dc.add_argument("--check", action="store_true",
                    help="write nothing; exit 1 naming each page whose blocks are stale")
    dc.set_defaults(func=cli_analyse.cmd_docs)

def main(argv=None) -> int:
    signal.signal(signal.SIGTERM, _sigterm)
    a = parser().parse_args(argv)
    try:
        return a.func(a)
    except params.ParameterError as exc:
        print(f"elastogranular: invalid parameter: {exc}", file=sys.stderr)
        return 2
    except FileNotFoundError as exc:
        print(f"elastogranular {a.cmd}: no such file: {exc.filename}", file=sys.stderr)
        return 2
    except json.JSONDecodeError as exc:
        print(f"elastogranular {a.cmd}: not valid JSON ({exc})", file=sys.stderr)
        return 2
    except BrokenPipeError:  # e.g. `elastogranular params | head`
        sys.stderr.close()
        return 0
    except KeyboardInterrupt:
        print("elastogranular: interrupted; no record written", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())

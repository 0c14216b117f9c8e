"""Command line: what the workflow rules call, and what a user runs by hand.

  elastogranular run --mu 0.4 --B 0.166 --S-i 1.2 --seed 1 --out DIR [--config FILE]
  elastogranular run --scene pile --mu 0.3 --seed 1 --out DIR
  elastogranular run --scene ring_compression --B 0.166 --out DIR
  elastogranular run --scene pour --mu 0.4 --seed 1 --out POUR    (a shared pour)
  elastogranular run --mu 0.4 --B 0.166 --S-i 1.2 --seed 1 --pour POUR/record.nc --out DIR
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
from pathlib import Path

import numpy as np

from . import __version__, config, params, presets


def _sigterm(signum, frame):  # turn SIGTERM (e.g. from snakemake) into a clean interrupt
    raise KeyboardInterrupt


def _run_state_point(a):
    """A planned run from its folder's state point: resolved and validated by the planner,
    used as it is (the sweep flags and config blocks belong to a run by hand)."""
    from . import runner

    given = [f for f, v in (("--mu", a.mu), ("--B", a.B), ("--S-i", a.S_i), ("--seed", a.seed),
                            ("--config", a.config), ("--config-json", a.config_json),
                            ("--preset", a.preset), ("--set", a.set)) if v is not None]
    if given:
        raise params.ParameterError(f"--state-point holds the whole run: drop {', '.join(given)}")
    point = json.loads(Path(a.state_point).read_text())
    missing = [k for k in ("scene", "preset", "run_id", "params") if k not in point]
    if missing:
        raise params.ParameterError(f"--state-point {a.state_point}: no {', '.join(missing)}")
    scene = point["scene"]
    path = runner.run_scene(point["params"], a.out, scene_kind=scene, ranks=a.ranks,
                            threads=a.threads, timeout=a.timeout, preset=point["preset"],
                            pour=a.pour, run_id=point["run_id"], validated=True)
    return scene, path


def cmd_run(a) -> int:
    from . import runner

    if a.state_point:
        scene, path = _run_state_point(a)
        return _report_run(a, scene, path)
    cfg = config.load_run_config(a.config)
    if a.preset:
        cfg["preset"] = a.preset
    if a.config_json:
        extra = json.loads(a.config_json)
        cfg.update({k: v for k, v in extra.items() if v is not None})
    sweep = {"mu": a.mu, "B": a.B, "S_i": a.S_i, "seed": a.seed}
    missing = [k for k in config.SCENE_KEYS[a.scene] if sweep[k] is None]
    if missing:
        flags = ", ".join("--" + k.replace("_", "-") for k in missing)
        raise params.ParameterError(f"scene {a.scene} needs {flags}")
    p = config.resolve(cfg, sweep, a.set, a.scene)
    path = runner.run_scene(p, a.out, scene_kind=a.scene, ranks=a.ranks, threads=a.threads,
                            timeout=a.timeout, preset=cfg.get("preset", "standard"),
                            pour=a.pour)
    return _report_run(a, a.scene, path)


def _report_run(a, scene: str, path) -> int:
    from . import record

    ds = record.read(path)
    status = ds.attrs["status"]
    print(json.dumps({"record": str(path), "scene": scene, "status": status,
                      **{k: float(ds[k]) for k in record.REQUIRED[scene]},
                      "wall_time_s": float(ds["wall_time"]), "steps": int(ds["steps"])}))
    return 0 if status == "ok" or not a.strict else 3


def cmd_theory(a) -> int:
    from . import theory

    given = {k: v for k, v in (("mu", a.mu), ("B", a.B), ("rho_g", a.rho), ("g", a.g),
                               ("H_i", a.H), ("R_mold", a.R), ("h", a.h)) if v is not None}
    p = params.validate(given, scene="pile")  # ranges only: the theory has no loops to place
    if p["B"] <= 0:
        raise params.ParameterError(f"B = {p['B']:g} J; allowed: 0 < B <= 100 J (the bending "
                                    "branch needs a bending coefficient)")
    r = theory.critical_spacing(p["mu"], p["B"], p["rho_g"], p["g"], p["H_i"], p["R_mold"],
                                p["h"])

    def plain(v):
        v = v.item() if hasattr(v, "item") else v
        return None if isinstance(v, float) and not np.isfinite(v) else v  # valid JSON
    print(json.dumps({k: plain(v) for k, v in r.items()}))
    return 0


def read_listing(path: str) -> list[Path]:
    """Record paths from a listing file (one per line; the workflow's record lists)."""
    return [Path(x) for x in Path(path).read_text().split("\n") if x.strip()]


def cmd_gather(a) -> int:
    from . import gather

    cfg = json.loads(a.config_json) if a.config_json else {}
    state = json.loads(Path(a.refine).read_text()) if a.refine else None
    ds = gather.gather(read_listing(a.records), cfg, state)
    gather.write_netcdf(ds, a.out)
    print(f"gathered {ds.attrs['n_runs_ok']}/{ds.attrs['n_runs']} ok runs into {a.out}")
    return 0


def cmd_merge(a) -> int:
    import xarray as xr

    from . import gather

    try:
        ds = gather.merge([xr.load_dataset(h) for h in a.heights], list(a.heights))
    except ValueError as exc:
        raise params.ParameterError(str(exc)) from None
    gather.write_netcdf(ds, a.out)
    print(f"merged {len(a.heights)} passes ({ds.attrs['n_runs_ok']}/{ds.attrs['n_runs']} ok "
          f"runs) into {a.out}")
    return 0


def cmd_fit(a) -> int:
    import xarray as xr

    from . import gather

    reading_cfg = {"rule": a.gamma_rule, "quantile": a.gamma_quantile,
                   "plateau_fraction": a.plateau_fraction, "keep": a.keep}
    repose = xr.load_dataset(a.repose) if a.repose else None
    with xr.open_dataset(a.heights) as h:
        ds = gather.fit_all(h.load(), gamma=a.gamma, min_points=a.min_points, n_boot=a.n_boot,
                            level=a.level, reading_cfg=reading_cfg, repose=repose)
    gather.write_netcdf(ds, a.out)
    for mu in ds["mu"].values:
        for B in ds["B"].values:
            s = ds.sel(mu=mu, B=B)
            print(f"mu={mu:.3f} B={B:.3g} J: gamma {float(s.gamma_line):.3f}; "
                  f"S_c/d by height {estimate_text(s, 'S_c_mle')}, by escape "
                  f"{estimate_text(s, 'S_c_escape')}; transition "
                  f"{estimate_text(s, 'transition')}; Appendix A {estimate_text(s, 'fit')}; theory "
                  f"{float(s.theory_S_c_over_d):.3f} ({str(s.theory_branch.values)})")
    return 0


def estimate_text(s, which: str) -> str:
    """One (mu, B) estimate of critical_spacing.nc as text: value [interval], or a bound."""
    from . import reading

    if which in reading.READINGS:
        val, lo, hi = (float(s[f"{which}{k}_over_d"]) for k in ("", "_lo", "_hi"))
        bound, bval = str(s[f"{which}_bound"].values), float(s[f"{which}_bound_over_d"])
        why = str(s[f"{which}_reason"].values)
    elif which == "transition":
        val, lo, hi = (float(s[f"S_c_transition{k}_over_d"]) for k in ("", "_lo", "_hi"))
        bound, bval = str(s.S_c_transition_bound.values), float(s.S_c_transition_bound_over_d)
        why = str(s.S_c_transition_reason.values)
    else:
        val, lo, hi = (float(s[k]) for k in ("S_c_over_d", "S_c_over_d_boot_lo",
                                             "S_c_over_d_boot_hi"))
        bound, bval, why = str(s.S_c_bound.values), float(s.S_c_bound_over_d), str(
            s.fit_reason.values)
    if bound:
        return f"{bound} {bval:.2f}"
    if val != val:
        return f"n/a ({why})"
    return f"{val:.2f} [{lo:.2f}, {hi:.2f}]" if lo == lo else f"{val:.2f} ({why})"


def cmd_reading_report(a) -> int:
    from . import reading_report

    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(reading_report.from_files(a.root))
    print(f"wrote {a.out}")
    return 0


def cmd_table(a) -> int:
    import xarray as xr

    from . import gather

    if len(a.critical) != len(a.heights):
        raise params.ParameterError("table: give one --heights per --critical")
    pairs = [(xr.load_dataset(c), xr.load_dataset(h))
             for c, h in zip(a.critical, a.heights, strict=True)]
    text = (gather.map_table(pairs) if a.map or len(pairs) > 1
            else gather.critical_table(*pairs[0]))
    Path(a.out).write_text(text)
    print(text)
    return 0


def cmd_compression_table(a) -> int:
    import xarray as xr

    from . import collect

    text = collect.compression_table(xr.load_dataset(a.data), xr.load_dataset(a.critical))
    Path(a.out).write_text(text)
    print(text)
    return 0


def _outcome(path: Path) -> dict:
    """What refinement reads of a run: its H_f/H_i and status."""
    from . import record

    ds = record.read(path)
    return {"ratio": float(ds["H_f_over_H_i"]), "status": ds.attrs["status"]}


def cmd_refine(a) -> int:
    """One refinement round of a study (main, a refined side study or accuracy_cost): read
    the runs so far, plan the next."""
    from . import study

    allowed = ("main", *study.REFINED_SIDE, "accuracy_cost")
    if a.study not in allowed:
        raise params.ParameterError(f"--study {a.study!r}; allowed: {', '.join(allowed)}")
    cfg = json.loads(a.config_json)
    if a.round == 0:
        runs = (study.plan_accuracy(cfg, cfg["accuracy_cost"]) if a.study == "accuracy_cost"
                else study.plan_study(cfg, a.study))
    else:
        prev = json.loads(Path(a.previous).read_text())
        if prev["round"] != a.round - 1:
            raise params.ParameterError(f"--previous is round {prev['round']}, not {a.round - 1}")
        runs = prev["runs"] + prev["next"]
    results = {r["path"]: _outcome(Path(a.results) / r["path"] / "record.nc") for r in runs}
    if a.study != "accuracy_cost":
        state = study.refine_round(cfg, runs, results, a.round, a.study)
    else:
        state = study.accuracy_round(cfg, cfg["accuracy_cost"], runs, results, a.round,
                                     float(cfg["fit"]["gamma"]))
    Path(a.out).write_text(json.dumps(state, indent=1, sort_keys=True))
    for c in state["chains"]:
        who = f"{c['variant']} " if "variant" in c else ""
        B = "rigid" if c["B"] is None else f"{c['B']:.3g}"
        print(f"{who}mu={c['mu']:.3f} B={B} seed={c['seed']}: {c['kind']} "
              f"[{c['lo']:.3g}, {c['hi']:.3g}] d {c['end'] or 'next'}")
    print(f"round {a.round}: {len(runs)} runs so far, {len(state['next'])} next")
    return 0


def cmd_plot(a) -> int:
    from . import figures

    style = json.loads(a.style) if a.style else {}
    figures.render(a.figure, a.out, style, heights=a.heights, critical=a.critical,
                   data=a.data, rigid=a.rigid, sweep=a.sweep, records=a.records,
                   renderer=a.renderer)
    return 0


def cmd_collect(a) -> int:
    from . import collect, gather

    paths = read_listing(a.records)
    cfg = json.loads(a.config_json) if a.config_json else {}
    if a.study == "repose":
        ds = collect.repose(paths, cfg)
        for mu in ds["mu"].values:
            x = ds.sel(mu=mu)
            print(f"mu={mu:.3f}: repose angle {float(x.repose_angle_mean):.1f} deg "
                  f"(seeds {', '.join(f'{v:.1f}' for v in x.repose_angle.values)}), "
                  f"arctan mu = {float(x.arctan_mu):.1f} deg")
    elif a.study == "loop_bending":
        ds = collect.loop_bending(paths, cfg)
        for v in ds["variable"].values:
            x = ds.sel(variable=v)
            print(f"{v}: slope {float(x.slope):.2f} +- {float(x.slope_sigma):.2f} "
                  f"(of the max: {float(x.slope_of_max):.2f} +- {float(x.slope_of_max_sigma):.2f}"
                  f"; without the saddle: {float(x.slope_of_local):.2f} +- "
                  f"{float(x.slope_of_local_sigma):.2f}), model {float(x.model_slope):g}")
    elif a.study == "ring":
        ds = collect.ring(paths[0], cfg)
        print(f"ring: max |Delta/l sim / elastica - 1| = "
              f"{100 * ds.attrs['max_abs_relative_error']:.2f} % over F l^2/EI "
              f"{float(ds.F_l2_over_EI.min()):.3g}..{float(ds.F_l2_over_EI.max()):.3g}")
    elif a.study == "compression":
        ds = collect.compression(paths, cfg)
        for k in range(ds.sizes["run"]):
            x = ds.isel(run=k)
            kind = "rigid rings" if int(x.rigid) else f"B {float(x.B):g} J"
            mode = str(x.failure_mode.attrs["flag_meanings"]).split()[int(x.failure_mode)] \
                if int(x.failure_mode) >= 0 else "-"
            print(f"{str(x.run.values)} ({kind}): peak {float(x.peak_stress):.4g} Pa"
                  f"{' (bound)' if float(x.peak_is_bound) == 1 else ''} at strain "
                  f"{float(x.strain_at_peak):.3f}, {mode}, {str(x.status.values)}")
    else:
        ds = collect.pedestal(paths, cfg)
        for k in range(ds.sizes["run"]):
            x = ds.isel(run=k)
            print(f"{str(x.run.values)}: final spacing mean {float(x.spacing_mean_over_d):.3f} d,"
                  f" median {float(x.spacing_median_over_d):.3f} d, "
                  f"{int(x.n_removed)} grains fell off, H_f/H_i {float(x.H_f_over_H_i):.3f}")
    gather.write_netcdf(ds, a.out)
    return 0


def _accuracy_collect(cfg: dict, state: dict, paths: list[Path], partial: bool):
    """Score the accuracy study's records (grouped by variant via the state's runs)."""
    from . import __version__, accuracy, gather, provenance

    planned = state["runs"] + (state["next"] if partial else [])
    variant_of = {r["path"]: r["variant"] for r in planned}
    groups: dict[str, list[Path]] = {}
    for path in paths:
        key = next((k for k in variant_of if path.as_posix().endswith(k + "/record.nc")), None)
        if key is None:
            raise params.ParameterError(f"accuracy collect: {path} is not a run of the "
                                        "refinement state")
        groups.setdefault(variant_of[key], []).append(path)
    if not partial and not state["done"]:
        raise params.ParameterError(f"accuracy collect: the state is round {state['round']}, "
                                    "not the last (use --partial)")
    heights, crit = {}, {}
    for vid, mine in groups.items():
        heights[vid] = gather.gather(mine, cfg)
        crit[vid] = gather.fit_all(heights[vid], cfg["gamma"], n_boot=cfg["n_boot"],
                                   level=cfg["level"])
    ds = accuracy.score(cfg["study"], heights, crit, state, cfg["n_boot"], cfg["level"])
    ds.attrs.update(provenance.attrs())
    ds.attrs["lammps_version"] = ",".join(sorted({h.attrs.get("lammps_version", "")
                                                  for h in heights.values()} - {""}))
    ds.attrs["package_version"] = __version__
    ds.attrs["config"] = json.dumps(cfg, sort_keys=True)
    ds.attrs["partial"] = int(not state["done"])
    ds.attrs["n_runs_collected"] = sum(len(p) for p in groups.values())
    for v in ds["variant"].values:
        for ln in ds["line"].values:
            y = ds.sel(variant=v, line=ln)
            print(f"{v} {ln}: S_c {float(y.S_c_transition_over_d):.3f} d "
                  f"[{float(y.S_c_transition_lo_over_d):.3f}, "
                  f"{float(y.S_c_transition_hi_over_d):.3f}] "
                  f"{str(y.S_c_transition_bound.values)}"
                  f"{float(y.S_c_transition_bound_over_d):.3g}; dS_c vs numerics ref "
                  f"{float(y.dS_c_vs_numerics_reference_over_d):+.3f}, vs protocol ref "
                  f"{float(y.dS_c_vs_protocol_reference_over_d):+.3f}")
    return ds


def cmd_accuracy(a) -> int:
    from . import accuracy, gather

    if a.action in ("collect", "partial"):
        cfg = json.loads(a.config_json)
        if a.action == "collect":
            state = json.loads(Path(a.refine).read_text())
            ds = _accuracy_collect(cfg, state, read_listing(a.records), a.partial)
        else:  # the rounds replayed over the records that exist so far
            from . import study

            res = Path(a.results)
            finished = {f.parent.relative_to(res).as_posix(): _outcome(f)
                        for f in res.glob("accuracy_cost/*/*/record.nc")}
            # the top-level scene and run blocks, if the study was planned with any
            scfg = {"scene": cfg.get("scene", {}),
                    "run": cfg.get("run", {"ranks": 1, "timeout_s": 3600})}
            state = study.accuracy_replay(scfg, cfg["study"], finished, float(cfg["gamma"]))
            paths = [res / r["path"] / "record.nc" for r in state["runs"]]
            ds = _accuracy_collect(cfg, state, paths, True)
        gather.write_netcdf(ds, a.out)
        return 0
    import xarray as xr

    table = accuracy.table_markdown(xr.load_dataset(a.data))
    Path(a.out).write_text(table)
    print(table)
    return 0


def cmd_splice(a) -> int:
    """Put a generated table between a markdown file's markers (a step the user runs)."""
    from . import accuracy

    path = Path(a.into)
    path.write_text(accuracy.splice(path.read_text(), Path(a.table).read_text(), a.mark))
    print(f"spliced {a.table} into {a.into} between its {a.mark} markers")
    return 0


def cmd_schema(a) -> int:
    out = {"scene": params.json_schema_properties(params.PHYSICS),
           "numerics": params.json_schema_properties(params.NUMERICS)}
    for k in params.SWEEP_KEYS:
        out["scene"].pop(k)
    print(json.dumps(out, indent=2))
    return 0


def parameter_table() -> str:
    """Markdown table of every run parameter (docs/parameters.md embeds it; a test keeps
    it current)."""
    rows = ["| key | default | allowed | units | meaning | default's source |",
            "|---|---|---|---|---|---|"]
    for block, table in (("physics", params.PHYSICS), ("numerics", params.NUMERICS)):
        rows.append(f"| **{block}** | | | | | |")
        for k, p in table.items():
            lo = "" if p.lo is None else f"{'>' if p.lo_open else '≥'} {p.lo:g}"
            hi = "" if p.hi is None else f"≤ {p.hi:g}"
            allowed = ", ".join(x for x in (lo, hi) if x) or "true/false"
            src = params.SOURCE.get(k, "numerics: the standard preset (presets.py)")
            rows.append(f"| `{k}` | {p.default} | {allowed} | {p.units} | {p.doc} | {src} |")
    return "\n".join(rows)


def cmd_params(a) -> int:
    print(parameter_table())
    return 0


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
    r.set_defaults(func=cmd_run)
    t = sub.add_parser("theory", help="the paper's reduced-order S_c/d")
    t.add_argument("--mu", type=float, required=True)
    t.add_argument("--B", type=float, required=True, help="[J]")
    for k, hlp in (("rho", "grain density [kg m-3]"), ("g", "[m s-2]"), ("H", "column height [m]"),
                   ("R", "column radius [m]"), ("h", "loop thickness [m]")):
        t.add_argument(f"--{k}", type=float, help=hlp)
    t.set_defaults(func=cmd_theory)
    g = sub.add_parser("gather", help="run records -> heights.nc")
    g.add_argument("--records", required=True,
                   help="a file listing the run records, one path per line")
    g.add_argument("--config-json", help="the study config as JSON (provenance)")
    g.add_argument("--refine", help="the last refinement round's state (JSON), if refined")
    g.add_argument("--out", required=True)
    g.set_defaults(func=cmd_gather)
    mg = sub.add_parser("merge", help="several passes' heights.nc -> one heights.nc")
    mg.add_argument("--heights", required=True, nargs="+", help="each pass's heights.nc")
    mg.add_argument("--out", required=True)
    mg.set_defaults(func=cmd_merge)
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
    f.set_defaults(func=cmd_fit)
    rr = sub.add_parser("reading-report", help="the committed critical_spacing.nc files and "
                        "the coverage and design-replay benchmarks -> docs/s_c_reading.md")
    rr.add_argument("--root", default=".", help="the repository root (results/ below it)")
    rr.add_argument("--out", default="docs/s_c_reading.md")
    rr.set_defaults(func=cmd_reading_report)
    tb = sub.add_parser("table", help="critical_spacing.nc -> the S_c table of "
                        "docs/critical_spacing.md (markdown)")
    tb.add_argument("--critical", required=True, nargs="+")
    tb.add_argument("--heights", required=True, nargs="+")
    tb.add_argument("--map", action="store_true", help="the S_c map table over (mu, B, "
                    "rho_g), with 1/beta_he and the difference from the theory (default "
                    "with more than one --critical)")
    tb.add_argument("--out", required=True)
    tb.set_defaults(func=cmd_table)
    ct = sub.add_parser("compression-table", help="compression.nc -> the "
                        "compression table of docs/compression.md (markdown)")
    ct.add_argument("--data", required=True, help="compression.nc")
    ct.add_argument("--critical", required=True, help="the main study's critical_spacing.nc")
    ct.add_argument("--out", required=True)
    ct.set_defaults(func=cmd_compression_table)

    rf = sub.add_parser("refine", help="one refinement round: runs so far -> the next round")
    rf.add_argument("--study", default="main", help="the refined study: main, a refined "
                    "side study (study.REFINED_SIDE) or accuracy_cost (default: main)")
    rf.add_argument("--config-json", required=True, help="grid, preset, scene, numerics, run, "
                    "fit and refine blocks as JSON")
    rf.add_argument("--round", type=int, required=True, help="this round (0: the start grid)")
    rf.add_argument("--previous", help="the state of the previous round (round >= 1)")
    rf.add_argument("--results", required=True, help="the results folder the runs live in")
    rf.add_argument("--out", required=True, help="this round's state (JSON)")
    rf.set_defaults(func=cmd_refine)

    pl = sub.add_parser("plot", help="render one figure (PNG and PDF)")
    pl.add_argument("figure")
    pl.add_argument("--heights")
    pl.add_argument("--critical")
    pl.add_argument("--data", help="a side study's netCDF (ring, repose, pedestal)")
    pl.add_argument("--rigid", help="critical_spacing.nc of the rigid-ring study")
    pl.add_argument("--sweep", help="critical_spacing.nc of the beta_he sweep")
    pl.add_argument("--records", help="comma-separated run records (column_snapshots)")
    pl.add_argument("--renderer", choices=("auto", "ovito", "matplotlib"),
                    help="column_snapshots renderer (default auto: OVITO if installed)")
    pl.add_argument("--out", required=True, help="output path without extension")
    pl.add_argument("--style", help="JSON style options")
    pl.set_defaults(func=cmd_plot)
    co = sub.add_parser("collect", help="side-study records -> one netCDF")
    co.add_argument("study", choices=("repose", "ring", "pedestal", "loop_bending",
                                      "compression"))
    co.add_argument("--records", required=True,
                    help="a file listing the run records, one path per line")
    co.add_argument("--config-json", help="the study config as JSON (provenance)")
    co.add_argument("--out", required=True)
    co.set_defaults(func=cmd_collect)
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
    ac.set_defaults(func=cmd_accuracy)
    sp = sub.add_parser("splice", help="put a generated table between a markdown file's "
                        "markers (docs/numerics_and_cost.md's accuracy-cost-table)")
    sp.add_argument("--table", required=True, help="e.g. results/accuracy_cost_table.md")
    sp.add_argument("--into", "--readme", dest="into", default="docs/numerics_and_cost.md",
                    help="the markdown file holding the markers")
    sp.add_argument("--mark", default="accuracy-cost-table")
    sp.set_defaults(func=cmd_splice)
    pt = sub.add_parser("params", help="print the parameter table (markdown)")
    pt.set_defaults(func=cmd_params)
    s = sub.add_parser("schema", help="print the JSON schema of scene/numerics keys")
    s.set_defaults(func=cmd_schema)
    return ap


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

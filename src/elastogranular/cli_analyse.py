"""The command line's analysis commands: gather, merge, fit, tables, the reading report,
refinement rounds, figures, side-study datasets, the accuracy study and the docs' splice."""

from __future__ import annotations

import json
from pathlib import Path

from . import compression_data, estimates, params, s_c_tables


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
        ds = estimates.fit_all(h.load(), gamma=a.gamma, min_points=a.min_points,
                               n_boot=a.n_boot, level=a.level, reading_cfg=reading_cfg,
                               repose=repose)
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


    if len(a.critical) != len(a.heights):
        raise params.ParameterError("table: give one --heights per --critical")
    pairs = [(xr.load_dataset(c), xr.load_dataset(h))
             for c, h in zip(a.critical, a.heights, strict=True)]
    text = (s_c_tables.map_table(pairs) if a.map or len(pairs) > 1
            else s_c_tables.critical_table(*pairs[0]))
    Path(a.out).write_text(text)
    print(text)
    return 0


def cmd_compression_table(a) -> int:
    import xarray as xr


    text = compression_data.compression_table(xr.load_dataset(a.data),
                                              xr.load_dataset(a.critical))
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
    from . import accuracy, study, study_kinds

    allowed = ("main", *study_kinds.REFINED_SIDE, "accuracy_cost")
    if a.study not in allowed:
        raise params.ParameterError(f"--study {a.study!r}; allowed: {', '.join(allowed)}")
    cfg = json.loads(a.config_json)
    if a.round == 0:
        runs = (accuracy.plan_accuracy(cfg, cfg["accuracy_cost"]) if a.study == "accuracy_cost"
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
        state = accuracy.accuracy_round(cfg, cfg["accuracy_cost"], runs, results, a.round,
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
                   data=a.data, rigid=a.rigid, sweep=a.sweep, helix=a.helix,
                   records=a.records,
                   renderer=a.renderer)
    return 0


def cmd_collect(a) -> int:
    from . import gather
    from .study_kinds import COLLECTORS

    paths = read_listing(a.records)
    cfg = json.loads(a.config_json) if a.config_json else {}
    c = COLLECTORS[a.study]
    ds = c.dataset(paths, cfg)
    for line in c.summary(ds):
        print(line)
    gather.write_netcdf(ds, a.out)
    return 0


def _accuracy_collect(cfg: dict, state: dict, paths: list[Path], partial: bool):
    """Score the accuracy study's records (grouped by variant via the state's runs)."""
    from . import __version__, accuracy_score, gather, provenance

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
        crit[vid] = estimates.fit_all(heights[vid], cfg["gamma"], n_boot=cfg["n_boot"],
                                      level=cfg["level"])
    ds = accuracy_score.score(cfg["study"], heights, crit, state, cfg["n_boot"], cfg["level"])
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
    from . import accuracy_table, gather

    if a.action in ("collect", "partial"):
        cfg = json.loads(a.config_json)
        if a.action == "collect":
            state = json.loads(Path(a.refine).read_text())
            ds = _accuracy_collect(cfg, state, read_listing(a.records), a.partial)
        else:  # the rounds replayed over the records that exist so far
            from . import accuracy

            res = Path(a.results)
            finished = {f.parent.relative_to(res).as_posix(): _outcome(f)
                        for f in res.glob("accuracy_cost/*/*/record.nc")}
            # the top-level scene and run blocks, if the study was planned with any
            scfg = {"scene": cfg.get("scene", {}),
                    "run": cfg.get("run", {"ranks": 1, "timeout_s": 3600})}
            state = accuracy.accuracy_replay(scfg, cfg["study"], finished, float(cfg["gamma"]))
            paths = [res / r["path"] / "record.nc" for r in state["runs"]]
            ds = _accuracy_collect(cfg, state, paths, True)
        gather.write_netcdf(ds, a.out)
        return 0
    import xarray as xr

    table = accuracy_table.table_markdown(xr.load_dataset(a.data))
    Path(a.out).write_text(table)
    print(table)
    return 0


def cmd_docs(a) -> int:
    """Every generated block of docs/ from the files it is made of (docs_blocks.blocks)."""
    from . import docs_blocks

    stale = []
    for page, text in docs_blocks.render(a.root).items():
        path = Path(a.root, "docs", page)
        if path.read_text() != text:
            stale.append(page)
            if not a.check:
                path.write_text(text)
    verb = "stale" if a.check else "rewritten"
    print(f"docs: {verb}: {', '.join(stale)}" if stale else "docs: every generated block "
          "is current")
    return 1 if stale and a.check else 0


def cmd_splice(a) -> int:
    """Put a generated table between a markdown file's markers (a step the user runs)."""
    from . import markers

    path = Path(a.into)
    path.write_text(markers.splice(path.read_text(), Path(a.table).read_text(), a.mark))
    print(f"spliced {a.table} into {a.into} between its {a.mark} markers")
    return 0

# Figures: one rule per figure (figure_<name>), one module each in
# src/elastogranular/figures/. The module and the shared style are inputs, so editing a
# figure's module reruns that figure alone; a style edit in the config reruns only it.

# figure -> (report category, input files by the figure module's keyword)
FIGURE_RULES = {}
for _fig in FIGURES:
    if _fig in eg_kinds.RECORD_FIGURES:
        continue
    _inputs = eg_study.figure_inputs(_fig, PLAN)
    if _inputs:
        FIGURE_RULES[_fig] = (
            (
                "Main study"
                if _fig in eg_kinds.STUDIES["main"].figures
                else "Side studies"
            ),
            {k: f"{RESULTS}/{v}" for k, v in _inputs.items()},
        )

for _fig, (_category, _inputs) in FIGURE_RULES.items():

    rule:
        name:
            f"figure_{_fig}"
        input:
            **_inputs,
            code=FIGURE_CODE / f"{_fig}.py",
            style_code=FIGURE_CODE / "style.py",
        output:
            png=report(
                f"{RESULTS}/figures/{_fig}.png",
                caption=CAPTIONS[_fig],
                category=_category,
            ),
            pdf=f"{RESULTS}/figures/{_fig}.pdf",
        log:
            f"{RESULTS}/logs/figure_{_fig}/figure_{_fig}.log",
        benchmark:
            f"{RESULTS}/benchmarks/figure_{_fig}/figure_{_fig}.tsv"
        localrule: True
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        params:
            figure=_fig,
            style=json.dumps(figure_style(_fig), sort_keys=True),
            args=" ".join(f"--{k} {v}" for k, v in _inputs.items()),
            prefix=lambda wc, output: output.png[: -len(".png")],
        message:
            f"render figure {_fig}"
        shell:
            "elastogranular plot {params.figure} {params.args} --out {params.prefix} "
            "--style '{params.style}' > {log} 2>&1"


# Figures drawn from run records (the final particles they store).
RECORD_FIGURES = {}
if "column_snapshots" in FIGURES:
    try:
        _snap = eg_study.snapshot_runs(config, PLAN["main"])
    except eg_params.ParameterError as exc:
        raise WorkflowError(str(exc)) from None
    RECORD_FIGURES["column_snapshots"] = (
        [f"{RESULTS}/{r['path']}/record.nc" for r in _snap],
        "Main study",
        f"--renderer {config['snapshots']['renderer']}",
    )
for _fig, _kind in eg_kinds.TRAJECTORY_FIGURES.items():
    if _fig in FIGURES:  # its kind's first run's trajectory
        RECORD_FIGURES[_fig] = (records(_kind)[:1], "Side studies", "")

for _fig, (_records, _category, _extra) in RECORD_FIGURES.items():
    _files = result_files(eg_kinds.figure_files(_fig))

    rule:
        name:
            f"figure_{_fig}"
        input:
            records=_records,
            code=FIGURE_CODE / f"{_fig}.py",
            style_code=FIGURE_CODE / "style.py",
        output:
            [
                (
                    report(f, caption=CAPTIONS[_fig], category=_category)
                    if f.endswith((".png", ".gif"))
                    else f
                )
                for f in _files
            ],
        log:
            f"{RESULTS}/logs/figure_{_fig}/figure_{_fig}.log",
        benchmark:
            f"{RESULTS}/benchmarks/figure_{_fig}/figure_{_fig}.tsv"
        localrule: True
        threads: 1
        resources:
            mem_mb=2000,
            runtime=10,
        params:
            figure=_fig,
            style=json.dumps(figure_style(_fig), sort_keys=True),
            records=lambda wc, input: ",".join(input.records),
            extra=_extra,
            prefix=lambda wc, output: output[0].rsplit(".", 1)[0],
        message:
            f"render figure {_fig} from its run records"
        shell:
            "elastogranular plot {params.figure} --records {params.records} {params.extra} "
            "--out {params.prefix} --style '{params.style}' > {log} 2>&1"

# Figures: one rule per figure (figure_<name>), one module each in
# src/elastogranular/figures/; a style edit reruns only that figure.

# name -> (report category, input files by the figure module's keyword)
FIGURE_RULES = {f: ("Main study", {"heights": f"{RESULTS}/heights.nc",
                                   "critical": f"{RESULTS}/critical_spacing.nc"})
                for f in FIGURES}
FIGURE_RULES.update({f: ("Side studies", inputs) for f, (study, inputs) in SCENE_FIGURES.items()
                     if study in STUDIES})

for _fig, (_category, _inputs) in FIGURE_RULES.items():

    rule:
        name:
            f"figure_{_fig}"
        localrule: True
        input:
            **_inputs,
        output:
            png=report(f"{RESULTS}/figures/{_fig}.png", caption=f"../report/{_fig}.rst",
                       category=_category),
            pdf=f"{RESULTS}/figures/{_fig}.pdf",
        params:
            figure=_fig,
            style=json.dumps(figure_style(_fig), sort_keys=True),
            prefix=f"{RESULTS}/figures/{_fig}",
            args=" ".join(f"--{k} {v}" for k, v in _inputs.items()),
        log:
            f"{RESULTS}/logs/figure_{_fig}/figure_{_fig}.log",
        benchmark:
            f"{RESULTS}/benchmarks/figure_{_fig}/figure_{_fig}.tsv"
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        message:
            f"render figure {_fig}"
        shell:
            "elastogranular plot {params.figure} {params.args} --out {params.prefix} "
            "--style '{params.style}' > {log} 2>&1"


SNAP = config.get("snapshots")
if SNAP:

    def snapshot_records():
        g = GRID[(GRID.mu == float(SNAP["mu"])) & (GRID.B == float(SNAP["B"]))
                 & (GRID.seed == int(SNAP["seed"]))]
        if g.empty:
            raise WorkflowError(f"snapshots: no runs with mu = {SNAP['mu']}, B = {SNAP['B']}, "
                                f"seed = {SNAP['seed']} in the grid (allowed: grid.mu "
                                f"{config['grid']['mu']}, grid.B {config['grid']['B']}, "
                                f"grid.seeds {config['grid']['seeds']})")
        return [record_path(r) for r in g.index]

    rule figure_column_snapshots:
        localrule: True
        input:
            snapshot_records(),
        output:
            png=report(f"{RESULTS}/figures/column_snapshots.png",
                       caption="../report/column_snapshots.rst", category="Main study"),
            pdf=f"{RESULTS}/figures/column_snapshots.pdf",
        params:
            style=json.dumps(figure_style("column_snapshots"), sort_keys=True),
            prefix=f"{RESULTS}/figures/column_snapshots",
            records=lambda wc, input: ",".join(input),
            renderer=SNAP["renderer"],
        log:
            f"{RESULTS}/logs/figure_column_snapshots/figure_column_snapshots.log",
        benchmark:
            f"{RESULTS}/benchmarks/figure_column_snapshots/figure_column_snapshots.tsv"
        threads: 1
        resources:
            mem_mb=2000,
            runtime=10,
        message:
            "render the final columns across S_i (mu = {SNAP[mu]}, seed {SNAP[seed]})"
        shell:
            "elastogranular plot column_snapshots --records {params.records} "
            "--renderer {params.renderer} --out {params.prefix} --style '{params.style}' "
            "> {log} 2>&1"

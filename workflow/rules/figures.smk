# Figures: one rule per figure (figure_<name>), one module each in
# src/elastogranular/figures/; a style edit reruns only that figure.

for _fig in FIGURES:

    rule:
        name:
            f"figure_{_fig}"
        localrule: True
        input:
            heights=f"{RESULTS}/heights.nc",
            critical=f"{RESULTS}/critical_spacing.nc",
        output:
            png=f"{RESULTS}/figures/{_fig}.png",
            pdf=f"{RESULTS}/figures/{_fig}.pdf",
        params:
            figure=_fig,
            style=json.dumps(figure_style(_fig), sort_keys=True),
            prefix=f"{RESULTS}/figures/{_fig}",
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
            "elastogranular plot {params.figure} --heights {input.heights} "
            "--critical {input.critical} --out {params.prefix} --style '{params.style}' "
            "> {log} 2>&1"

# Adaptive refinement of the main study's spacings (config refine:): round 0 is the grid;
# each checkpoint reads the runs so far and plans the next round's bisection spacings
# (elastogranular.study.refine_round), until every chain has ended. Round k's state,
# results/refine/main/round<k>.json, lists every run so far, the chains and the next runs.


checkpoint refine:
    input:
        previous=lambda wc: refine_state(int(wc.k) - 1) if int(wc.k) > 0 else [],
        records=lambda wc: round_records(int(wc.k)),
    output:
        f"{RESULTS}/refine/main/round{{k}}.json",
    log:
        f"{RESULTS}/logs/refine/round{{k}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/refine/round{{k}}.tsv"
    localrule: True
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        cfg=refine_config(),
        results=lambda wc, output: str(Path(output[0]).parents[2]),
        previous=lambda wc, input: (
            f"--previous {input.previous}" if input.previous else ""
        ),
    message:
        "refinement round {wildcards.k}: bisect each seed's standing/collapsed bracket"
    shell:
        "elastogranular refine --config-json '{params.cfg}' --round {wildcards.k} "
        "{params.previous} --results {params.results} --out {output} > {log} 2>&1"

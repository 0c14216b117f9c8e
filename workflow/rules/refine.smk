# Adaptive refinement of a study's spacings: the main study (config refine:) and the
# accuracy-cost study (accuracy_cost.refine). Round 0 is the start grid; each checkpoint
# reads the runs so far and plans the next round's spacings (elastogranular.study
# refine_round / accuracy_round), until every chain has ended. Round k's state,
# results/refine/<study>/round<k>.json, lists every run so far, the chains and the next runs.


checkpoint refine:
    input:
        previous=lambda wc: (
            refine_state(wc.refined, int(wc.k) - 1) if int(wc.k) > 0 else []
        ),
        records=lambda wc: round_records(wc.refined, int(wc.k)),
    output:
        f"{RESULTS}/refine/{{refined}}/round{{k}}.json",
    log:
        f"{RESULTS}/logs/refine/{{refined}}/round{{k}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/refine/{{refined}}/round{{k}}.tsv"
    localrule: True
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        cfg=lambda wc: refine_config(wc.refined),
        results=lambda wc, output: str(Path(output[0]).parents[2]),
        previous=lambda wc, input: (
            f"--previous {input.previous}" if input.previous else ""
        ),
    message:
        "{wildcards.refined} refinement round {wildcards.k}: bracket each chain's switch"
    shell:
        "elastogranular refine --study {wildcards.refined} --config-json '{params.cfg}' "
        "--round {wildcards.k} {params.previous} --results {params.results} "
        "--out {output} > {log} 2>&1"

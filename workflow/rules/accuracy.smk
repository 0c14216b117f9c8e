# The accuracy-cost study (target: accuracy_cost): every variant of the numerics (presets,
# and knobs moved alone from the base preset) on a fixed set of cases, scored against the
# reference preset. Runs live in results/accuracy_cost/<size>/<variant>/<run>/record.nc;
# their blocks are looked up in ACCURACY_RUNS (common.smk), never parsed from the path.

if ACCURACY:

    rule simulate_accuracy_cost:
        output:
            record=f"{RESULTS}/accuracy_cost/{{size}}/{{sim}}/{{run}}/record.nc",
        wildcard_constraints:
            size="reduced|full_size",
            sim=r"[A-Za-z0-9_.+-]+",
        params:
            mu=accuracy_param("mu"),
            B=accuracy_param("B"),
            S_i=accuracy_param("S_i"),
            seed=accuracy_param("seed"),
            blocks=lambda wc: json.dumps(accuracy_param("blocks")(wc), sort_keys=True),
            timeout=ACCURACY.get("timeout_s", config["run"]["timeout_s"]),
        log:
            f"{RESULTS}/logs/simulate_accuracy_cost/{{size}}/{{sim}}/{{run}}.log",
        benchmark:
            f"{RESULTS}/benchmarks/simulate_accuracy_cost/{{size}}/{{sim}}/{{run}}.tsv"
        threads: 1  # one rank: costs compare at equal parallelism
        resources:
            mem_mb=1500,
            runtime=ACCURACY.get("timeout_s", config["run"]["timeout_s"]) // 60 + 1,
            tasks=1,
            cpus_per_task=1,
        message:
            "simulate accuracy-cost run {wildcards.size}/{wildcards.sim}/{wildcards.run}"
        shell:
            "elastogranular run --mu {params.mu} --B {params.B} --S-i {params.S_i} "
            "--seed {params.seed} --config-json '{params.blocks}' --ranks 1 "
            "--timeout {params.timeout} --out $(dirname {output.record}) > {log} 2>&1"

    rule collect_accuracy_cost:
        localrule: True
        input:
            accuracy_records(),
        output:
            f"{RESULTS}/accuracy_cost.nc",
        params:
            cfg=json.dumps({"study": ACCURACY, "gamma": config["fit"]["gamma"]}, sort_keys=True),
            runs_dir=f"{RESULTS}/accuracy_cost",
        log:
            f"{RESULTS}/logs/collect_accuracy_cost/collect_accuracy_cost.log",
        benchmark:
            f"{RESULTS}/benchmarks/collect_accuracy_cost/collect_accuracy_cost.tsv"
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        message:
            "score every accuracy-cost variant against the reference into {output}"
        shell:
            "elastogranular accuracy collect --config-json '{params.cfg}' "
            "--runs-dir {params.runs_dir} --out {output} > {log} 2>&1"

    rule accuracy_cost_table:
        localrule: True
        input:
            f"{RESULTS}/accuracy_cost.nc",
        output:
            f"{RESULTS}/accuracy_cost_table.md",
        params:
            readme=f"--readme {ACCURACY['readme']}" if ACCURACY.get("readme") else "",
        log:
            f"{RESULTS}/logs/accuracy_cost_table/accuracy_cost_table.log",
        benchmark:
            f"{RESULTS}/benchmarks/accuracy_cost_table/accuracy_cost_table.tsv"
        threads: 1
        resources:
            mem_mb=500,
            runtime=5,
        message:
            "write the accuracy-cost table to {output} (and the README between its markers)"
        shell:
            "elastogranular accuracy table --data {input} --out {output} {params.readme} "
            "> {log} 2>&1"

    rule accuracy_cost:
        localrule: True
        input:
            f"{RESULTS}/accuracy_cost.nc",
            f"{RESULTS}/accuracy_cost_table.md",
            f"{RESULTS}/figures/accuracy_cost.png",
            f"{RESULTS}/figures/accuracy_cost.pdf",
        message:
            "the accuracy-cost study is complete"

# The accuracy-cost study (target: accuracy_cost): every variant's S_c on the configured
# (mu, B) lines, refined chain by chain (refine.smk) on shared pours, scored against a
# numerics and a protocol reference into an error budget. Its runs are planned by
# elastogranular.study / accuracy (folders accuracy_cost/<variant>/<run id>) and simulated
# by the one simulate rule. docs/numerics_and_cost.md's table is spliced by a separate step:
# elastogranular splice (see docs/README.md).

if "accuracy_cost" in PLAN:

    rule collect_accuracy_cost:
        input:
            records=listing("accuracy_cost"),
            refine=refine_input("accuracy_cost"),
        output:
            f"{RESULTS}/accuracy_cost.nc",
        log:
            f"{RESULTS}/logs/collect_accuracy_cost/collect_accuracy_cost.log",
        benchmark:
            f"{RESULTS}/benchmarks/collect_accuracy_cost/collect_accuracy_cost.tsv"
        localrule: True
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        params:
            cfg=json.dumps(
                {
                    "study": config["accuracy_cost"],
                    "gamma": config["fit"]["gamma"],
                    "n_boot": config["fit"]["n_boot"],
                    "level": config["fit"]["level"],
                },
                sort_keys=True,
            ),
        message:
            "score every accuracy-cost variant against the reference into {output}"
        shell:
            "elastogranular accuracy collect --config-json '{params.cfg}' "
            "--records {input.records} --refine {input.refine} --out {output} > {log} 2>&1"

    rule accuracy_cost_table:
        input:
            f"{RESULTS}/accuracy_cost.nc",
        output:
            f"{RESULTS}/accuracy_cost_table.md",
        log:
            f"{RESULTS}/logs/accuracy_cost_table/accuracy_cost_table.log",
        benchmark:
            f"{RESULTS}/benchmarks/accuracy_cost_table/accuracy_cost_table.tsv"
        localrule: True
        threads: 1
        resources:
            mem_mb=500,
            runtime=5,
        message:
            "write the accuracy-cost table to {output}"
        shell:
            "elastogranular accuracy table --data {input} --out {output} > {log} 2>&1"

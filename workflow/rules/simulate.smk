# Expensive stage: one LAMMPS column per (mu, B, S_i, seed). Depends on no analysis code.


rule simulate:
    output:
        record=f"{RESULTS}/runs/{{preset}}/{{run}}/record.nc",
    params:
        mu=run_param("mu"),
        B=run_param("B"),
        S_i=run_param("S_i"),
        seed=run_param("seed"),
        blocks=json.dumps(RUN_BLOCKS, sort_keys=True),
        ranks=config["run"]["ranks"],
        timeout=config["run"]["timeout_s"],
    log:
        f"{RESULTS}/logs/simulate/{{preset}}/{{run}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/simulate/{{preset}}/{{run}}.tsv"
    threads: config["run"]["ranks"]
    resources:
        mem_mb=1500,
        runtime=config["run"]["timeout_s"] // 60 + 1,
        tasks=config["run"]["ranks"],  # MPI ranks: SLURM --ntasks
        cpus_per_task=1,
    message:
        "simulate column {wildcards.run} ({wildcards.preset} numerics)"
    shell:
        "elastogranular run --mu {params.mu} --B {params.B} --S-i {params.S_i} "
        "--seed {params.seed} --config-json '{params.blocks}' --ranks {params.ranks} "
        "--timeout {params.timeout} --out $(dirname {output.record}) > {log} 2>&1"

# Expensive stage: one LAMMPS run per planned run folder, for every study (main grid,
# side studies, accuracy variants) and every shared pour (results/pours/<id>) they start
# from. Depends on no analysis code.


rule simulate:
    input:
        pour=lambda wc: pour_record(wc.path),
    output:
        record=f"{RESULTS}/{{path}}/record.nc",
    log:
        f"{RESULTS}/logs/simulate/{{path}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/simulate/{{path}}.tsv"
    threads: lambda wc: run_of(wc.path)["ranks"]
    resources:
        mem_mb=1500,
        runtime=lambda wc: int(run_of(wc.path)["timeout_s"]) // 60 + 1,
        tasks=lambda wc: run_of(wc.path)["ranks"],  # MPI ranks: SLURM --ntasks
        cpus_per_task=1,
    params:
        # the run resolved and validated once, by the planner; the runner reads it back
        point=lambda wc: eg_study.state_point(run_of(wc.path)),
        pour=lambda wc, input: f"--pour {input.pour}" if input.pour else "",
        ranks=run_field("ranks"),
        timeout=run_field("timeout_s"),
        out=lambda wc, output: str(Path(output.record).parent),
    message:
        "simulate {wildcards.path}"
    run:
        write_state_point(params.point, params.out)
        shell(
            "elastogranular run --state-point {params.out}/state_point.json {params.pour} "
            "--ranks {params.ranks} --timeout {params.timeout} --out {params.out} "
            "> {log} 2>&1"
        )


# A study's record paths as a file: gather and collect read it, so no command line
# grows with the number of runs.
rule record_list:
    input:
        lambda wc: records(wc.study),
    output:
        f"{RESULTS}/records/{{study}}.txt",
    log:
        f"{RESULTS}/logs/record_list/{{study}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/record_list/{{study}}.tsv"
    localrule: True
    threads: 1
    resources:
        mem_mb=200,
        runtime=5,
    message:
        "list the {wildcards.study} study's run records"
    run:
        write_listing(input, output[0], log[0])

# Side studies: the paper's other scenes, each its own target (rigid_rings, pedestal, pile,
# ring_compression, loop_bending, animation). Runs live in
# results/<study>/runs/<preset>/<run>/record.nc; their parameters are looked up in
# SCENE_GRIDS (common.smk) by run id, never parsed from the path. The rigid-ring study's
# gather and fit are analyse.smk's.

rule simulate_scene:
    output:
        record=f"{RESULTS}/{{scene}}/runs/{{preset}}/{{run}}/record.nc",
    wildcard_constraints:
        scene="rigid_rings|pedestal|pile|ring_compression|loop_bending|animation",
        run=r"[A-Za-z0-9_.+-]+",
    params:
        mu=scene_param("mu"),
        B=scene_param("B"),
        S_i=scene_param("S_i"),
        seed=scene_param("seed"),
        kind=lambda wc: STUDY_SCENE[wc.scene],
        blocks=lambda wc: json.dumps(run_blocks(wc.scene, wc.run), sort_keys=True),
        ranks=config["run"]["ranks"],
        timeout=config["run"]["timeout_s"],
    log:
        f"{RESULTS}/logs/simulate_scene/{{scene}}/{{preset}}/{{run}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/simulate_scene/{{scene}}/{{preset}}/{{run}}.tsv"
    threads: config["run"]["ranks"]
    resources:
        mem_mb=1500,
        runtime=config["run"]["timeout_s"] // 60 + 1,
        tasks=config["run"]["ranks"],
        cpus_per_task=1,
    message:
        "simulate {wildcards.scene} {wildcards.run} ({wildcards.preset} numerics)"
    shell:
        "elastogranular run --scene {params.kind} {params.mu} {params.B} {params.S_i} "
        "{params.seed} --config-json '{params.blocks}' --ranks {params.ranks} "
        "--timeout {params.timeout} --out $(dirname {output.record}) > {log} 2>&1"


COLLECT = {"pile": ("repose", f"{RESULTS}/repose.nc"),
           "loop_bending": ("loop_bending", f"{RESULTS}/loop_bending.nc"),
           "ring_compression": ("ring", f"{RESULTS}/ring_compression.nc"),
           "pedestal": ("pedestal", f"{RESULTS}/pedestal.nc")}

for _name, (_study, _out) in COLLECT.items():
    if _name not in SCENE_GRIDS:
        continue

    rule:
        name:
            f"collect_{_name}"
        localrule: True
        input:
            scene_records(_name),
        output:
            _out,
        params:
            study=_study,
            rows=scene_rows(_name),
            runs_dir=f"{RESULTS}/{_name}/runs/{study_preset(_name)}",
            provenance=json.dumps({**_scene_blocks(_name), "study": SCENE_CFG[_name]},
                                  sort_keys=True),
        log:
            f"{RESULTS}/logs/collect_{_name}/collect_{_name}.log",
        benchmark:
            f"{RESULTS}/benchmarks/collect_{_name}/collect_{_name}.tsv"
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        message:
            f"collect the {_name} runs into {_out}"
        shell:
            "elastogranular collect {params.study} --rows-json '{params.rows}' "
            "--runs-dir {params.runs_dir} --config-json '{params.provenance}' --out {output} "
            "> {log} 2>&1"


if "animation" in SCENE_GRIDS:

    rule figure_lift_animation:
        localrule: True
        input:
            scene_records("animation")[0],
        output:
            report(f"{RESULTS}/figures/lift_animation.gif", caption="../report/lift_animation.rst",
                   category="Side studies"),
        params:
            style=json.dumps(figure_style("lift_animation"), sort_keys=True),
            prefix=f"{RESULTS}/figures/lift_animation",
        log:
            f"{RESULTS}/logs/figure_lift_animation/figure_lift_animation.log",
        benchmark:
            f"{RESULTS}/benchmarks/figure_lift_animation/figure_lift_animation.tsv"
        threads: 1
        resources:
            mem_mb=2000,
            runtime=10,
        message:
            "animate the mold lift of {input}"
        shell:
            "elastogranular plot lift_animation --records {input} --out {params.prefix} "
            "--style '{params.style}' > {log} 2>&1"


def scene_target(name):
    if name == "animation":
        return [f"{RESULTS}/figures/lift_animation.gif"]
    outs = {"rigid_rings": [f"{RESULTS}/rigid_rings/critical_spacing.nc"],
            "pedestal": [f"{RESULTS}/pedestal.nc"], "pile": [f"{RESULTS}/repose.nc"],
            "loop_bending": [f"{RESULTS}/loop_bending.nc"],
            "ring_compression": [f"{RESULTS}/ring_compression.nc"]}[name]
    figs = [f for f, (s, _) in SCENE_FIGURES.items() if s == name]
    return outs + [f"{RESULTS}/figures/{f}.{e}" for f in figs for e in ("png", "pdf")]


for _name in SCENE_GRIDS:

    rule:
        name:
            _name
        localrule: True
        input:
            scene_target(_name),
        message:
            f"the {_name} study is complete"


if SCENE_GRIDS:

    rule scenes:
        localrule: True
        input:
            [f for n in SCENE_GRIDS for f in scene_target(n)],
        message:
            "every side study is complete"

# Side studies: the paper's other scenes, each its own target (rigid_rings, pedestal, pile,
# ring_compression). Runs live in results/<scene>/runs/<preset>/<run>/record.nc; their
# parameters are looked up in SCENE_GRIDS by run id, never parsed from the path.

SCENE_CFG = dict(config.get("scenes", {}))
for _study in ("loop_bending", "animation"):
    if config.get(_study):
        SCENE_CFG[_study] = config[_study]
# Study -> the scene it runs (loop_bending runs columns of several geometries).
STUDY_SCENE = {"rigid_rings": "rigid_rings", "pedestal": "pedestal", "pile": "pile",
               "ring_compression": "ring_compression", "loop_bending": "column",
               "animation": "column"}
GEOMETRY_KEYS = ("H_i", "R_mold", "d", "h")


def _scene_blocks(name, geometry=None):
    """Run blocks of a side study: the study's, with the scene's own overrides on top."""
    c = SCENE_CFG[name]
    return {"preset": PRESET,
            "scene": {**config["scene"], **c.get("scene", {}), **(geometry or {})},
            "numerics": {**config["numerics"], **c.get("numerics", {})}}


def _loop_bending_rows(c) -> list[dict]:
    """The base geometry, then each variable of c['vary'] moved alone, for every seed."""
    cases = [("base", dict(c["base"]))]
    for var, values in c["vary"].items():
        cases += [(var, {**c["base"], var: v}) for v in values]
    rows = []
    for varied, geo in cases:
        for seed in c["seeds"]:
            rid = (f"H{geo['H_i']:.3f}_R{geo['R_mold']:.3f}_d{geo['d']:.4f}_h{geo['h']:.4f}"
                   f"_s{int(seed)}")
            rows.append({"run_id": rid, "mu": c["mu"], "B": c["B"], "S_i": c["S_i"],
                         "seed": int(seed), "varied": varied, **geo})
    return rows


def run_blocks(name, run):
    """The blocks one run is made with (a loop_bending run carries its own geometry)."""
    row = SCENE_GRIDS[name].loc[run]
    geo = {k: float(row[k]) for k in GEOMETRY_KEYS} if name == "loop_bending" else None
    return _scene_blocks(name, geo)


def _scene_grid(name) -> pd.DataFrame:
    c = SCENE_CFG[name]
    keys = eg_cli.SCENE_KEYS[STUDY_SCENE[name]]
    if name == "loop_bending":
        df = pd.DataFrame(_loop_bending_rows(c))
        if df["run_id"].duplicated().any():
            raise WorkflowError("loop_bending: geometries collide after rounding the run id")
        for r in df.to_dict("records"):
            try:
                eg_cli.resolve(_scene_blocks(name, {k: r[k] for k in GEOMETRY_KEYS}),
                               {k: r[k] for k in keys}, scene="column")
            except eg_params.ParameterError as exc:
                raise WorkflowError(f"invalid loop_bending run {r['run_id']}: {exc}") from None
        return df.set_index("run_id", drop=False)
    vals = {"mu": c.get("mu", [None]), "B": c.get("B", [None]), "S_i": c.get("S_i", [None]),
            "seed": c.get("seeds", [None])}
    if not isinstance(vals["B"], list):
        vals["B"] = [vals["B"]]
    rows = [{"mu": mu, "B": B, "S_i": S, "seed": seed} for mu in vals["mu"] for B in vals["B"]
            for S in vals["S_i"] for seed in vals["seed"]]
    df = pd.DataFrame(rows)
    kind = STUDY_SCENE[name]
    df.insert(0, "run_id", [eg_params.scene_run_id(kind, r.mu or 0, r.B or 0, r.S_i or 0,
                                                   r.seed or 0) for r in df.itertuples()])
    for r in df.itertuples():
        sweep = {k: getattr(r, k) for k in keys}
        try:
            eg_cli.resolve(_scene_blocks(name), sweep, scene=kind)
        except eg_params.ParameterError as exc:
            raise WorkflowError(f"invalid {name} run {r.run_id}: {exc}") from None
    return df.set_index("run_id", drop=False)


SCENE_GRIDS = {name: _scene_grid(name) for name in SCENE_CFG}
if "pedestal" in SCENE_GRIDS:  # its S/S_c needs the main study's S_c at the same mu, B
    _p = SCENE_GRIDS["pedestal"]
    for _k, _g in (("mu", "mu"), ("B", "B")):
        _miss = sorted(set(_p[_k]) - set(float(x) for x in config["grid"][_g]))
        if _miss:
            raise WorkflowError(f"scenes.pedestal.{_k} values {_miss} are not in grid.{_g} "
                                f"(allowed: {config['grid'][_g]})")


def scene_records(name):
    return [f"{RESULTS}/{name}/runs/{PRESET}/{r}/record.nc" for r in SCENE_GRIDS[name].index]


def scene_param(key):
    def f(wc):
        v = SCENE_GRIDS[wc.scene].loc[wc.run, key]
        return "" if pd.isna(v) else f"--{key.replace('_', '-')} {v}"

    return f


def scene_rows(name, B_value=None):
    df = SCENE_GRIDS[name].reset_index(drop=True)
    df = df[[c for c in df.columns if c in ("run_id", "mu", "B", "S_i", "seed", "varied",
                                            *GEOMETRY_KEYS)]]
    if B_value is not None:
        df = df.assign(B=B_value)
    return json.dumps(df.where(df.notna(), None).to_dict("records"))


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
            runs_dir=f"{RESULTS}/{_name}/runs/{PRESET}",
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


if "rigid_rings" in SCENE_GRIDS:

    rule gather_rigid_rings:
        localrule: True
        input:
            scene_records("rigid_rings"),
        output:
            f"{RESULTS}/rigid_rings/heights.nc",
        params:
            # B = infinity: a rigid ring does not bend (the theory's beta_he = 0)
            grid=scene_rows("rigid_rings", B_value=float("inf")),
            runs_dir=f"{RESULTS}/rigid_rings/runs/{PRESET}",
            provenance=json.dumps(_scene_blocks("rigid_rings"), sort_keys=True),
        log:
            f"{RESULTS}/logs/gather_rigid_rings/gather_rigid_rings.log",
        benchmark:
            f"{RESULTS}/benchmarks/gather_rigid_rings/gather_rigid_rings.tsv"
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        message:
            "gather the rigid-ring runs into heights.nc"
        shell:
            "elastogranular gather --grid-json '{params.grid}' --runs-dir {params.runs_dir} "
            "--config-json '{params.provenance}' --out {output} > {log} 2>&1"

    rule fit_rigid_rings:
        localrule: True
        input:
            f"{RESULTS}/rigid_rings/heights.nc",
        output:
            f"{RESULTS}/rigid_rings/critical_spacing.nc",
        params:
            gamma=config["fit"]["gamma"],
            min_points=config["fit"]["min_points"],
            n_boot=config["fit"]["n_boot"],
        log:
            f"{RESULTS}/logs/fit_rigid_rings/fit_rigid_rings.log",
        benchmark:
            f"{RESULTS}/benchmarks/fit_rigid_rings/fit_rigid_rings.tsv"
        threads: 1
        resources:
            mem_mb=1000,
            runtime=10,
        message:
            "fit S_c of the rigid-ring columns"
        shell:
            "elastogranular fit --heights {input} --out {output} --gamma {params.gamma} "
            "--min-points {params.min_points} --n-boot {params.n_boot} > {log} 2>&1"


# Side-study figures: name -> input files (keywords of the figure module's render).
SCENE_FIGURES = {
    "ring_compression": ("ring_compression", {"data": f"{RESULTS}/ring_compression.nc"}),
    "repose_angle": ("pile", {"data": f"{RESULTS}/repose.nc"}),
    "loop_bending": ("loop_bending", {"data": f"{RESULTS}/loop_bending.nc"}),
    "pedestal_spacings": ("pedestal", {"data": f"{RESULTS}/pedestal.nc",
                                       "critical": f"{RESULTS}/critical_spacing.nc"}),
    "rigid_vs_strings": ("rigid_rings", {"critical": f"{RESULTS}/critical_spacing.nc",
                                         "rigid": f"{RESULTS}/rigid_rings/critical_spacing.nc"}),
}

for _fig, (_scene, _inputs) in SCENE_FIGURES.items():
    if _scene not in SCENE_GRIDS:
        continue

    rule:
        name:
            f"figure_{_fig}"
        localrule: True
        input:
            **_inputs,
        output:
            png=report(f"{RESULTS}/figures/{_fig}.png", caption=f"../report/{_fig}.rst",
                       category="Side studies"),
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

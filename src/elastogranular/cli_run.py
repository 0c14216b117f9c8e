"""The command line's run commands: one run (by hand, or from a planned run's state
point), the theory, the parameter table and the schema."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml

from . import config, params, protocols, sources


def _run_state_point(a):
    """A planned run from its folder's state point: resolved and validated by the planner,
    used as it is (the sweep flags and config blocks belong to a run by hand)."""
    from . import runner

    given = [f for f, v in (("--mu", a.mu), ("--B", a.B), ("--S-i", a.S_i), ("--seed", a.seed),
                            ("--config", a.config), ("--config-json", a.config_json),
                            ("--preset", a.preset), ("--set", a.set)) if v is not None]
    if given:
        raise params.ParameterError(f"--state-point holds the whole run: drop {', '.join(given)}")
    point = json.loads(Path(a.state_point).read_text())
    missing = [k for k in ("scene", "preset", "run_id", "params") if k not in point]
    if missing:
        raise params.ParameterError(f"--state-point {a.state_point}: no {', '.join(missing)}")
    scene = point["scene"]
    path = runner.run_scene(point["params"], a.out, scene_kind=scene, ranks=a.ranks,
                            threads=a.threads, timeout=a.timeout, preset=point["preset"],
                            pour=a.pour, run_id=point["run_id"], validated=True)
    return scene, path


def cmd_run(a) -> int:
    from . import runner

    if a.state_point:
        scene, path = _run_state_point(a)
        return _report_run(a, scene, path)
    cfg = config.load_run_config(a.config)
    if a.preset:
        cfg["preset"] = a.preset
    if a.config_json:
        extra = json.loads(a.config_json)
        cfg.update({k: v for k, v in extra.items() if v is not None})
    sweep = {"mu": a.mu, "B": a.B, "S_i": a.S_i, "seed": a.seed}
    missing = [k for k in config.SCENE_KEYS[a.scene] if sweep[k] is None]
    if missing:
        flags = ", ".join("--" + k.replace("_", "-") for k in missing)
        raise params.ParameterError(f"scene {a.scene} needs {flags}")
    p = config.resolve(cfg, sweep, a.set, a.scene)
    path = runner.run_scene(p, a.out, scene_kind=a.scene, ranks=a.ranks, threads=a.threads,
                            timeout=a.timeout, preset=cfg.get("preset", "standard"),
                            pour=a.pour)
    return _report_run(a, a.scene, path)


def _report_run(a, scene: str, path) -> int:
    from . import record

    ds = record.read(path)
    status = ds.attrs["status"]
    print(json.dumps({"record": str(path), "scene": scene, "status": status,
                      **{k: float(ds[k]) for k in record.REQUIRED[scene]},
                      "wall_time_s": float(ds["wall_time"]), "steps": int(ds["steps"])}))
    return 0 if status == "ok" or not a.strict else 3


def cmd_theory(a) -> int:
    from . import theory

    given = {k: v for k, v in (("mu", a.mu), ("B", a.B), ("rho_g", a.rho), ("g", a.g),
                               ("H_i", a.H), ("R_mold", a.R), ("h", a.h)) if v is not None}
    p = params.validate(given, scene="pile")  # ranges only: the theory has no loops to place
    if p["B"] <= 0:
        raise params.ParameterError(f"B = {p['B']:g} J; allowed: 0 < B <= 100 J (the bending "
                                    "branch needs a bending coefficient)")
    r = theory.critical_spacing(p["mu"], p["B"], p["rho_g"], p["g"], p["H_i"], p["R_mold"],
                                p["h"])

    def plain(v):
        v = v.item() if hasattr(v, "item") else v
        return None if isinstance(v, float) and not np.isfinite(v) else v  # valid JSON
    print(json.dumps({k: plain(v) for k, v in r.items()}))
    return 0


def cmd_schema(a) -> int:
    if a.workflow:
        print(yaml.safe_dump(workflow_schema(), sort_keys=False), end="")
        return 0
    out = {"scene": params.json_schema_properties(params.PHYSICS),
           "protocol": protocols.json_schema()["properties"],
           "numerics": params.json_schema_properties(params.NUMERICS)}
    for k in params.SWEEP_KEYS:
        out["scene"].pop(k)
    print(json.dumps(out, indent=2))
    return 0


def workflow_schema() -> dict:
    """The workflow config's schema: the shared blocks' file with the kinds' blocks."""
    from . import study_kinds

    base = Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "config.schema.yaml"
    if not base.exists():
        raise params.ParameterError(f"{base} not found: the workflow's schema ships with "
                                    "the repository, not with the installed package")
    return study_kinds.workflow_schema(yaml.safe_load(base.read_text()))


def parameter_table() -> str:
    """Markdown table of every run parameter (docs/parameters.md embeds it; a test keeps
    it current)."""
    rows = ["| key | default | allowed | units | meaning | default's source |",
            "|---|---|---|---|---|---|"]
    for block, table in (("physics", params.PHYSICS), ("protocol", params.PROTOCOL),
                         ("numerics", params.NUMERICS)):
        rows.append(f"| **{block}** | | | | | |")
        for k, p in table.items():
            lo = "" if p.lo is None else f"{'>' if p.lo_open else '≥'} {p.lo:g}"
            hi = "" if p.hi is None else f"≤ {p.hi:g}"
            allowed = ", ".join(x for x in (lo, hi) if x) or "true/false"
            src = sources.SOURCE.get(k, "protocol: the lift protocol (protocols.py)" if k in
                                     params.PROTOCOL else
                                     "numerics: the standard preset (presets.py)")
            rows.append(f"| `{k}` | {p.default} | {allowed} | {p.units} | {p.doc} | {src} |")
    return "\n".join(rows)


def cmd_params(a) -> int:
    print(parameter_table())
    return 0

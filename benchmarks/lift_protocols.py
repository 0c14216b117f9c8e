"""Lift protocols on the same pours: does a cheap lift give the slow lift's columns?

Every column (mu, B, S_i, seed) is lifted by each protocol from the same shared pour, so a
difference between protocols is the lift's, not the packing's. Protocols (PROTOCOLS):
continuous lifts at 0.2, 0.1, 0.05, 0.02 and 0.01 m/s, instant removal, and staged lifts
(the mold rises lift_stage d at 0.2 or 0.5 m/s, then holds still while the grains move). Runs go
through ``elastogranular run`` into ``--runs`` (resumable: a column with a record is not
rerun; records are written whole or not at all). Prints, for each column, H_f/H_i and the
fraction of grains kept on the footprint under each protocol, whether its outcome by
height (H_f >= gamma H_i) and by escape (kept >= keep) matches the reference protocol's,
and each protocol's CPU seconds a column (sum and median, and the ratio to the 0.2 m/s
lift's on the same columns). Writes results/benchmarks/<--name>.json.

    python benchmarks/lift_protocols.py --mu 0.3 --S-i 1.5 1.75 2.0 --seeds 1 2 \
        --protocols lift0.2 lift0.02 staged1.0 staged0.5 --reference lift0.02
"""

from __future__ import annotations

import argparse
import socket
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)
import numpy as np

from elastogranular import findings_lift, protocol_scores, protocols, record

PROTOCOLS: dict[str, dict] = {
    **{f"lift{v:g}": {"lift_speed": v} for v in (0.2, 0.1, 0.05, 0.02, 0.01)},
    "instant": {"lift_speed": 0.0},
    # holds that end as soon as the mean grain KE is below ke_rest, checked at once
    **{f"staged{s:g}": {"lift_speed": 0.2, "lift_stage": s} for s in (0.5, 1.0)},
    # holds of at least 0.05 s (~1.5 sqrt(d/g): the grains a step leaves unsupported start
    # to move), then until the mean grain KE is below 1e-7 J (a slow lift's quiet level is
    # 1e-8 - 1e-10 J between the events its rim sets off, which reach 1e-6 - 5e-6 J)
    **{f"qs{s:g}": {"lift_speed": 0.2, "lift_stage": s, "t_hold_min": 0.05, "ke_hold": 1e-7}
       for s in (0.5, 1.0, 2.0)},
    # qs1 with looser holds: a hold ends once the mean grain KE is below ke_hold, after the
    # failures a step sets off have passed their peak (1e-6 - 5e-6 J) but before full rest
    **{f"qs1ke{k:g}": {"lift_speed": 0.2, "lift_stage": 1.0, "t_hold_min": 0.05,
                       "ke_hold": k} for k in (3e-7, 1e-6)},
    # fast steps: each step of lift_stage d at 0.5 m/s is over before the grains it leaves
    # unsupported start to move (0.023 s a d against sqrt(d/g) = 0.034 s), and its hold
    # waits for them: the rim never runs ahead of a flow, and the lift pays little for moving
    **{f"qs{s:g}v0.5": {"lift_speed": 0.5, "lift_stage": s, "t_hold_min": t, "ke_hold": 1e-6}
       for s, t in ((1.0, 0.05), (0.5, 0.03))},
    # the authors' public input's protocol (protocols.py): a frictional mold removed at
    # once after 0.25 s in it, viscous drag on grains and loops
    "authors": protocols.PROTOCOLS["authors"],
}
# qs1 is the named protocol staged (protocols.py) at the default lift_speed
assert PROTOCOLS["qs1"] == {"lift_speed": 0.2, **protocols.PROTOCOLS["staged"]}
# qs1v0.5 is the named protocol quasi_static where ke_rest is the default 1e-6 J
assert PROTOCOLS["qs1v0.5"] == {**protocols.PROTOCOLS["quasi_static"], "ke_hold": 1e-6}
# each with the fate-decided stop (numerics fate_stop): what it saves, and that no outcome
# changes
PROTOCOLS.update({f"{k}+fate": {**v, "fate_stop": True} for k, v in list(PROTOCOLS.items())})
FAST = "lift0.2"  # the cost reference: today's default lift


def _run(cmd: list[str], log: Path) -> None:
    with open(log, "w") as fh:
        subprocess.run(cmd, stdout=fh, stderr=subprocess.STDOUT, check=False)


def pour_cmd(runs: Path, mu: float, seed: int, sets: list[str]) -> tuple[list[str], Path]:
    out = runs / f"pour_mu{mu:g}_s{seed}"
    return (["elastogranular", "run", "--scene", "pour", "--mu", f"{mu:g}", "--seed",
             str(seed), "--out", str(out), *sets], out)


def column_dir(runs: Path, proto: str, mu: float, B: float, S: float, seed: int) -> Path:
    return runs / f"{proto}_mu{mu:g}_B{B:g}_S{S:g}_s{seed}"


def column_cmd(runs: Path, proto: str, mu: float, B: float, S: float, seed: int,
               sets: list[str], timeout: float) -> tuple[list[str], Path]:
    out = column_dir(runs, proto, mu, B, S, seed)
    extra = [a for k, v in PROTOCOLS[proto].items()
             for a in ("--set", f"{k}={str(v).lower() if isinstance(v, bool) else v}")]
    return (["elastogranular", "run", "--mu", f"{mu:g}", "--B", f"{B:g}", "--S-i", f"{S:g}",
             "--seed", str(seed), "--pour", str(runs / f"pour_mu{mu:g}_s{seed}" / "record.nc"),
             "--timeout", str(timeout), "--out", str(out), *sets, *extra], out)


def run_all(args, sets: list[str], earlier: dict) -> None:
    runs = Path(args.runs)
    runs.mkdir(parents=True, exist_ok=True)
    pours = [pour_cmd(runs, mu, s, sets) for mu in args.mu for s in args.seeds]
    # protocols interleaved column by column: their CPU ratio then pairs runs made under the
    # same load on this shared machine
    cols = [column_cmd(runs, pr, mu, B, S, s, sets, args.timeout) for mu in args.mu
            for B in args.B for S in args.S_i for s in args.seeds for pr in args.protocols
            if (mu, B, S, s, pr) not in earlier]
    with ThreadPoolExecutor(args.jobs) as pool:
        for stage in (pours, cols):
            todo = [(c, o) for c, o in stage if not (o / "record.nc").exists()]
            list(pool.map(lambda co: _run(co[0], co[1].parent / f"{co[1].name}.log"), todo))


def read(out: Path, machine: str) -> dict | None:
    path = out / "record.nc"
    if not path.exists():
        return None
    ds = record.read(path)
    if ds.attrs.get("status") != "ok":
        return {"status": ds.attrs.get("status")}
    return {"status": "ok", "H_f_over_H_i": float(ds["H_f_over_H_i"]),
            "kept": float(ds["n_remaining"]) / float(ds["n_grains"]),
            "cpu_s": float(ds["cpu_seconds"]), "simulated_s": float(ds["simulated_time"]),
            "steps": int(ds["steps"]), "machine": machine}


def carried(path: str | None) -> dict:
    """The column records of an earlier report of this benchmark, keyed (mu, B, S_i, seed,
    protocol): a study resumed on a machine without the earlier run directories keeps the
    columns those runs measured (each entry is the record those runs wrote, as read())."""
    if not path:
        return {}
    import json

    out = {}
    for rep in json.loads(Path(path).read_text()):
        for r in rep["columns"]:
            for pr, x in r.items():
                if isinstance(x, dict):
                    # reports from before the machine was named: one earlier machine
                    out[(r["mu"], r["B"], r["S_i"], r["seed"], pr)] = {"machine": "earlier",
                                                                        **x}
    return out


def rows(args, earlier: dict) -> list[dict]:
    runs = Path(args.runs)
    out = []
    for mu in args.mu:
        for B in args.B:
            for S in args.S_i:
                for s in args.seeds:
                    row = {"mu": mu, "B": B, "S_i": S, "seed": s}
                    for pr in args.protocols:
                        # this machine's record first; an earlier report's if none
                        row[pr] = (read(column_dir(runs, pr, mu, B, S, s), args.machine)
                                   or earlier.get((mu, B, S, s, pr)))
                    out.append(row)
    return out


def remade_pours(table: list[dict], earlier: dict, rerun: list[str]) -> dict:
    """For each protocol run again (--rerun): how far its new records are from the earlier
    report's on the same (mu, B, S_i, seed), i.e. whether pours remade from a seed on this
    machine are the earlier pours."""
    out = {}
    for pr in rerun:
        pairs = [(r[pr], earlier[(r["mu"], r["B"], r["S_i"], r["seed"], pr)]) for r in table
                 if r.get(pr) and r[pr]["status"] == "ok"
                 and (r["mu"], r["B"], r["S_i"], r["seed"], pr) in earlier
                 and earlier[(r["mu"], r["B"], r["S_i"], r["seed"], pr)]["status"] == "ok"]
        if pairs:
            out[pr] = {"columns": len(pairs),
                       "max_abs_dH": max(abs(a["H_f_over_H_i"] - b["H_f_over_H_i"])
                                         for a, b in pairs),
                       "max_abs_dkept": max(abs(a["kept"] - b["kept"]) for a, b in pairs)}
    return out


def outcomes(r: dict | None, gamma: float, keep: float) -> tuple[bool, bool] | None:
    if not r or r["status"] != "ok":
        return None
    return r["H_f_over_H_i"] >= gamma, r["kept"] >= keep


def t_interval(x: list[float], level: float = 0.9) -> tuple[float, float]:
    """A t-interval of the mean of paired differences (columns on one pour share its
    packing, so the columns of one seed are not independent: read it as descriptive)."""
    from scipy import stats

    if len(x) < 2:
        return (float("nan"), float("nan"))
    m, se = float(np.mean(x)), float(np.std(x, ddof=1) / np.sqrt(len(x)))
    h = float(stats.t.ppf(0.5 + level / 2, len(x) - 1)) * se
    return m - h, m + h


def summary(table: list[dict], protocols: list[str], ref: str, gamma: float, keep: float
            ) -> list[dict]:
    """Per protocol: columns, outcome matches with the reference (height, escape), the
    mean paired difference in H_f/H_i and kept with 90 % t-intervals, and CPU (sum,
    median, ratio to FAST on the columns both ran)."""
    out = []
    for pr in protocols:
        both = [r for r in table if outcomes(r[pr], gamma, keep) and outcomes(r[ref], gamma,
                                                                               keep)]
        same_h = sum(outcomes(r[pr], gamma, keep)[0] == outcomes(r[ref], gamma, keep)[0]
                     for r in both)
        same_e = sum(outcomes(r[pr], gamma, keep)[1] == outcomes(r[ref], gamma, keep)[1]
                     for r in both)
        dh = [r[pr]["H_f_over_H_i"] - r[ref]["H_f_over_H_i"] for r in both]
        dk = [r[pr]["kept"] - r[ref]["kept"] for r in both]
        ok = [r[pr] for r in table if r[pr] and r[pr]["status"] == "ok"]
        # CPU seconds are a machine's: the median over the machine that ran most of this
        # protocol's columns, the ratio over columns whose two runs shared a machine
        machines = [x.get("machine") for x in ok]
        where = max(set(machines), key=machines.count) if machines else None
        cpu = [x["cpu_s"] for x in ok if x.get("machine") == where]
        fast = [(r[pr]["cpu_s"], r[FAST]["cpu_s"]) for r in table
                if FAST in r and r[pr] and r[FAST] and r[pr]["status"] == r[FAST]["status"]
                == "ok" and r[pr].get("machine") == r[FAST].get("machine")]
        # the steps it runs on the columns the reference collapsed by both criteria (what a
        # fate-decided stop saves there)
        fell = [r for r in both if not any(outcomes(r[ref], gamma, keep))]
        s_pr, s_ref = (sum(r[x]["steps"] for r in fell) for x in (pr, ref))
        out.append({
            "protocol": pr, "settings": PROTOCOLS[pr], "columns": len(ok),
            "cpu_machine": where, "cpu_columns": len(cpu),
            "cpu_paired_with_lift0.2": len(fast),
            "collapsed_by_reference": len(fell),
            "steps_saved_on_collapsed": (1 - s_pr / s_ref) if s_ref else None,
            "paired_with_reference": len(both), "same_outcome_by_height": same_h,
            "same_outcome_by_escape": same_e,
            "mean_dH_f_over_H_i": float(np.mean(dh)) if dh else None,
            "dH_f_over_H_i_interval": t_interval(dh),
            "mean_dkept": float(np.mean(dk)) if dk else None,
            "dkept_interval": t_interval(dk),
            "cpu_s_sum": float(np.sum(cpu)), "cpu_s_median": float(np.median(cpu)) if cpu
            else None,
            "cpu_ratio_to_lift0.2": (float(sum(a for a, _ in fast) / sum(b for _, b in fast))
                                     if fast else None)})
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mu", type=float, nargs="+", default=[0.3])
    ap.add_argument("--B", type=float, nargs="+", default=[0.166])
    ap.add_argument("--S-i", type=float, nargs="+", default=[1.5, 1.75, 2.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--protocols", nargs="+", default=["lift0.2", "lift0.02", "staged1.0"],
                    choices=sorted(PROTOCOLS))
    ap.add_argument("--reference", default="lift0.02", choices=sorted(PROTOCOLS))
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="physical or numerics overrides of every run (e.g. rho_g=2500)")
    ap.add_argument("--gamma", type=float, default=0.9)
    ap.add_argument("--keep", type=float, default=0.9)
    ap.add_argument("--level", type=float, default=0.9, help="the S_c intervals' level")
    ap.add_argument("--runs", default="results/lift_protocols/runs")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=7200)
    ap.add_argument("--no-run", action="store_true", help="report what has run")
    ap.add_argument("--machine", default=socket.gethostname(),
                    help="the name this machine's runs carry in the report: CPU seconds are "
                         "compared only between runs of one machine")
    ap.add_argument("--previous", metavar="JSON",
                    help="an earlier report of this benchmark: its columns count where --runs "
                         "has no record (runs are then made only for the rest, on pours "
                         "remade from the same seeds)")
    ap.add_argument("--rerun", nargs="*", default=[], choices=sorted(PROTOCOLS),
                    help="protocols run again on this machine although --previous holds "
                         "their columns (CPU ratios need both runs on one machine); the "
                         "report gives how far the new records are from the earlier ones")
    ap.add_argument("--name", default="lift_protocols")
    args = ap.parse_args()
    protos = list(dict.fromkeys([*args.protocols, args.reference]))
    args.protocols = protos
    sets = [a for s in args.set for a in ("--set", s)]
    carried_all = carried(args.previous)
    earlier = {k: v for k, v in carried_all.items() if k[4] not in args.rerun}
    if not args.no_run:
        run_all(args, sets, earlier)
    table = rows(args, earlier)
    if not any(r[pr] for r in table for pr in protos):
        print(f"no column of this grid has a record in {args.runs}: nothing to report",
              file=sys.stderr)
        return 1
    width = max(len(p) for p in protos)
    print(f"H_f/H_i | kept, paired on each seed's pour (outcome by height at gamma = "
          f"{args.gamma:g}, by escape at keep = {args.keep:g}; * = differs from "
          f"{args.reference})")
    for r in table:
        print(f"mu {r['mu']:g} B {r['B']:g} S_i {r['S_i']:g} seed {r['seed']}")
        ref = outcomes(r[args.reference], args.gamma, args.keep)
        for pr in protos:
            x = r[pr]
            if not x or x["status"] != "ok":
                print(f"  {pr:<{width}}  {x['status'] if x else 'not run'}")
                continue
            o = outcomes(x, args.gamma, args.keep)
            flag = "".join("*" if ref and o[i] != ref[i] else " " for i in (0, 1))
            print(f"  {pr:<{width}}  {x['H_f_over_H_i']:.3f} | {x['kept']:.3f} {flag}  "
                  f"{x['cpu_s']:7.1f} CPU-s  {x['simulated_s']:.2f} s simulated")
    remade = remade_pours(table, carried_all, args.rerun)
    for pr, r in remade.items():
        print(f"{pr} rerun on pours remade from the seeds: {r['columns']} columns, largest "
              f"|change| in H_f/H_i {r['max_abs_dH']:.3g}, in kept {r['max_abs_dkept']:.3g}")
    summ = summary(table, protos, args.reference, args.gamma, args.keep)
    print(f"\nagainst {args.reference}: same outcome by height, by escape; mean paired "
          "difference in H_f/H_i and kept; CPU-s a column; CPU against lift0.2")
    for s in summ:
        def f(v, fmt):
            return "-" if v is None else format(v, fmt)
        saved = s["steps_saved_on_collapsed"]
        print(f"  {s['protocol']:<{width}}  {s['same_outcome_by_height']}/"
              f"{s['paired_with_reference']}, {s['same_outcome_by_escape']}/"
              f"{s['paired_with_reference']};  {f(s['mean_dH_f_over_H_i'], '+.3f')} "
              f"[{s['dH_f_over_H_i_interval'][0]:+.3f}, {s['dH_f_over_H_i_interval'][1]:+.3f}], "
              f"{f(s['mean_dkept'], '+.3f')} [{s['dkept_interval'][0]:+.3f}, "
              f"{s['dkept_interval'][1]:+.3f}];  median {f(s['cpu_s_median'], '.0f')} "
              f"(sum {s['cpu_s_sum']:.0f}); x{f(s['cpu_ratio_to_lift0.2'], '.2f')}; steps "
              f"saved on the {s['collapsed_by_reference']} the reference collapsed: "
              f"{f(saved and 100 * saved, '.0f')} %")
    s_c = protocol_scores.s_c_by_protocol(table, protos, args.reference, args.gamma,
                                          args.keep, args.level)
    print(f"\nS_c [d] by each criterion (censored normal MLE over the seeds' brackets, "
          f"{100 * args.level:g} % profile interval, or a bound), and S_c - S_c("
          f"{args.reference}) paired on the pours")
    for r in s_c:
        d = r.get("dS_c")
        print(f"  mu {r['mu']:g} {r['criterion']:<6} {r['protocol']:<{width}}  "
              f"{findings_lift.s_c_text(r)}  d: {findings_lift.s_c_text(d, '+')}  "
              f"({r['columns']} columns)")
    path = _output.write(args.name, [{"columns": table, "summary": summ, "s_c": s_c,
                                      "level": args.level,
                                      "reference": args.reference, "gamma": args.gamma,
                                      "keep": args.keep, "sets": args.set,
                                      "remade_pours": remade}])
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Physical effects, one module each; ``compose`` writes every scene's LAMMPS input.

All LAMMPS text lives in this package: the scenes' scripts come from ``compose``, and the
physics probes' one- and two-grain scripts from ``probes`` (with the same contact model).

An effect is a ``Block``: what it needs of the atom style, the style/coefficient lines it
owns, commands defined once (groups, computes, persistent fixes), fixes held only during
some protocol phases (``Span``), actions at phase boundaries, time-series columns and
health checks. A scene lists its blocks and its phases (scenes.py); ``compose`` turns
them into one input script, switching each span's fixes on and off at phase boundaries.
An effect that would do nothing for a parameter set is simply not listed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Span:
    """Commands defining fixes ``fix_ids``, held during ``phases`` (unfixed afterwards)."""

    fix_ids: tuple[str, ...]
    commands: tuple[str, ...]
    phases: frozenset[str]


@dataclass(frozen=True)
class Block:
    name: str  # the effect, as recorded in the run record
    parts: tuple[str, ...] = ()  # sub-effects recorded with it (e.g. friction models)
    atom_style: tuple[str, ...] = ()  # "bond", "angle", "dihedral" (sphere is always
    #                                   there), "mol"
    styles: tuple[str, ...] = ()  # pair/bond/angle styles, coefficients, exclusions
    setup: tuple[str, ...] = ()  # groups, computes, variables, persistent fixes
    spans: tuple[Span, ...] = ()
    actions: tuple[tuple[str, str], ...] = ()  # ("before:<phase>" | "after:<phase>", command)
    series: tuple[tuple[str, str], ...] = ()  # (column name, equal-style expression)
    health: tuple[tuple[str, str, float], ...] = ()  # (fix id, variable, upper bound)


@dataclass(frozen=True)
class Phase:
    name: str
    t_max: float  # [s]
    stop: str | None = None  # variable name: the phase ends early once it exceeds 0.5
    check: int | None = None  # steps between stop checks (None: the output interval)


HEALTH_EVERY = 50  # steps between health checks


def steps(t: float, dt: float) -> int:
    return max(1, int(math.ceil(t / dt)))


def atom_style(blocks) -> tuple[str, str]:
    """(atom_style line, Atoms section flavour) for the union of what blocks need."""
    need = {s for b in blocks for s in b.atom_style}
    if "dihedral" in need:
        return "atom_style hybrid sphere molecular", "hybrid"
    if "angle" in need:
        return "atom_style hybrid sphere angle", "hybrid"
    if "bond" in need:
        return "atom_style hybrid sphere bond", "hybrid"
    return "atom_style sphere", "sphere"


def needs_mol_property(blocks) -> bool:
    """Molecule ids without bonds (rigid rings): added with fix property/atom."""
    return any("mol" in b.atom_style for b in blocks) and atom_style(blocks)[1] == "sphere"


def compose(blocks, phases, dt: float, *, boundary: str, skin: float, every: int,
            n_types: int = 2, data_name: str = "data.lmp", title: str = "elastogranular scene"
            ) -> str:
    """The LAMMPS input script for these effects and this protocol."""
    blocks = list(blocks)
    style_line, _ = atom_style(blocks)
    out = [f"# {title} (generated from its effects; do not edit)",
           "# effects: " + " ".join(b.name for b in blocks),
           "units si", style_line, "atom_modify map array", f"boundary {boundary}",
           "newton off", "comm_modify vel yes"]
    if needs_mol_property(blocks):
        out += ["fix molprop all property/atom mol ghost yes",
                f"read_data {data_name} fix molprop NULL Molecules"]
    else:
        out.append(f"read_data {data_name}")
    out += [f"neighbor {skin:.6g} bin", "neigh_modify delay 0 every 1 check yes",
            "group grains type 1"] + (["group beads type 2"] if n_types > 1 else []) + [
            f"timestep {dt:.9g}"]
    for b in blocks:
        out += b.styles
    for b in blocks:
        out += b.setup
    series = [("time", "time")] + [s for b in blocks for s in b.series]
    for name, expr in series[1:]:
        out.append(f"variable s_{name} equal {expr}")
    checks = [x for b in blocks for x in b.health]
    if len(series) > 1:
        nan = "+".join(f"(v_s_{n}!=v_s_{n})" for n, _ in series[1:])
        out += [f"variable nanflag equal {nan}",
                f"fix health_nan all halt {HEALTH_EVERY} v_nanflag > 0.5 error hard message yes"]
    for fid, var, bound in checks:
        out.append(f"fix {fid} all halt {HEALTH_EVERY} {var} > {bound:.6g} error hard message yes")
    cols = " ".join(f"$(v_s_{n}:%.8g)" if n != "time" else "$(time:%.8g)" for n, _ in series)
    names = " ".join(n for n, _ in series)
    out += ["thermo_style custom step time atoms cpu",
            "thermo_modify lost error norm no flush yes",
            f"thermo {max(every, steps(0.05, dt))}",
            f'fix ts all print {every} "{cols}" file timeseries.txt screen no title "{names}"']
    active: list[Span] = []
    spans = [s for b in blocks for s in b.spans]
    acts = [a for b in blocks for a in b.actions]
    for ph in phases:
        out += [c for k, c in acts if k == f"before:{ph.name}"]
        want = [s for s in spans if ph.name in s.phases]
        for s in active:
            if s not in want:
                out += [f"unfix {f}" for f in s.fix_ids]
        for s in want:
            if s not in active:
                out += s.commands
        active = want
        # the simulated time the phase begins at, for the record's phase_start_times
        out.append(f'print "PHASE {ph.name} {ph.t_max:.6g} $(time:%.10g)"')
        if ph.stop:
            out.append(f"fix stop all halt {ph.check or every} v_{ph.stop} > 0.5 "
                       "error continue")
        out.append(f"run {steps(ph.t_max, dt) if ph.t_max > 0 else 0}")
        if ph.stop:
            out.append("unfix stop")
        out += [c for k, c in acts if k == f"after:{ph.name}"]
    out.append('print "PHASE done 0"')
    return "\n".join(out) + "\n"


def names(blocks) -> list[str]:
    """Every effect and sub-effect the blocks switch on (for the run record)."""
    return [n for b in blocks for n in (b.name, *b.parts)]

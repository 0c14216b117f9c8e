"""One column profiled by phase and by LAMMPS timer section, and candidate savings side by
side on the same pour.

The column (default: the default study's mu = 0.3, S_i = 1.5 d, seed 1, standard preset,
its protocol) is run from one shared pour under each variant, one after the other in this
process. For each variant it prints the CPU seconds, the loop seconds of each phase (pour,
relax, lift and its holds, settle) and of each timer section (Pair, Bond, Neigh, Comm,
Output, Modify, Other: LAMMPS's own breakdown), the ratio of its loop time to the base's,
and H_f/H_i, so that a saving that changes the physics shows. Variants:
- base: as the study runs it;
- health_every_500: the health checks (NaN, kinetic energy, overlap, bond strain) every
  500 steps instead of every 50; the overlap check computes every grain pair's distance;
- output_every_0.05: the time series every 0.05 s instead of every 0.01 s (output cadence
  is not part of a run's identity);
- skin_0.2d: neighbour skin 0.2 d instead of 0.1 d (fewer list builds, more pairs a build).
Writes results/benchmarks/<--name>.json.

    python benchmarks/column_profile.py [--protocol staged] [--variants base ...]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from contextlib import contextmanager, nullcontext
from pathlib import Path

import _output  # noqa: E402  (benchmarks/ is on sys.path when run as a script)

from elastogranular import config, effects, lammps_input, lammps_output, record, runner


@contextmanager
def patched(obj, name, value):
    old = getattr(obj, name)
    setattr(obj, name, value)
    try:
        yield
    finally:
        setattr(obj, name, old)


@contextmanager
def skin_scale(factor):
    """compose called with its skin times ``factor``."""
    compose = effects.compose

    def wider(*a, skin, **kw):
        return compose(*a, skin=skin * factor, **kw)

    with patched(lammps_input.effects, "compose", wider):
        yield


VARIANTS = {
    "base": (nullcontext, {}),
    "health_every_500": (lambda: patched(effects, "HEALTH_EVERY", 500), {}),
    "output_every_0.05": (nullcontext, {"output_every": 0.05}),
    "skin_0.2d": (lambda: skin_scale(2.0), {}),
}


def phase_group(name: str) -> str:
    return name.rstrip("0123456789") if name.startswith(("lift", "hold")) else name


def profile(record_path: Path) -> dict:
    ds = record.read(record_path)
    runs = lammps_output.log_profile((record_path.parent / "lammps.log").read_text())
    phases: dict[str, float] = {}
    for r in runs:
        g = phase_group(r["phase"])
        phases[g] = phases.get(g, 0.0) + r["loop_s"]
    sections = {s: sum(r[s] for r in runs) for s in lammps_output.SECTIONS}
    return {"status": ds.attrs["status"], "H_f_over_H_i": float(ds["H_f_over_H_i"]),
            "cpu_s": float(ds["cpu_seconds"]), "steps": int(ds["steps"]),
            "loop_s": sum(r["loop_s"] for r in runs), "runs": len(runs), "phases": phases,
            "sections": sections}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mu", type=float, default=0.3)
    ap.add_argument("--B", type=float, default=0.166)
    ap.add_argument("--S-i", type=float, default=1.5)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--preset", default="standard")
    ap.add_argument("--protocol", default="lift", help="the protocol's name (protocols.py)")
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    ap.add_argument("--name", default="column_profile")
    a = ap.parse_args()
    sweep = {"mu": a.mu, "B": a.B, "S_i": a.S_i, "seed": a.seed}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        pour = None
        for name in a.variants:
            ctx, numerics = VARIANTS[name]
            blocks = {"preset": a.preset, "protocol": {"name": a.protocol},
                      "numerics": numerics}
            p = config.resolve(blocks, sweep)
            out = Path(tmp) / name
            with ctx():
                path = runner.run_scene(p, out, preset=a.preset, pour=pour,
                                        progress=lambda s: None)
            pour = pour or out / "pour" / "record.nc"  # every variant lifts this pour
            rows.append({"variant": name, **profile(path)})
            print(json.dumps(rows[-1]), flush=True)
    base = rows[0]
    print(f"\n{'variant':<18} {'CPU s':>7} {'loop s':>7} {'x base':>7}  H_f/H_i   phases [s]; "
          "sections [% of loop]")
    for r in rows:
        ph = ", ".join(f"{k} {v:.1f}" for k, v in r["phases"].items())
        sec = ", ".join(f"{k} {100 * v / r['loop_s']:.0f}" for k, v in r["sections"].items()
                        if v / r["loop_s"] >= 0.005)
        print(f"{r['variant']:<18} {r['cpu_s']:7.1f} {r['loop_s']:7.1f} "
              f"{r['loop_s'] / base['loop_s']:7.3f}  {r['H_f_over_H_i']:.4f}   {ph}; {sec}")
    path = _output.write(a.name, [{"sweep": sweep, "preset": a.preset, "protocol": a.protocol,
                                   "rows": rows}])
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

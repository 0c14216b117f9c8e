"""What light grains cost, and what the numerics knobs in physical terms buy back.

The paper's simulations used grains of 70 kg/m^3 (the authors' public input). At the
same contact modulus their Rayleigh step is sqrt(2500/70) = 6x smaller than glass's, so
a column costs ~6x more steps. The physical-terms knobs (params.physical_knobs) carry the
standard preset's accuracy to them instead: ``max_overlap`` softens the grains to the
same largest overlap under the column's weight as standard glass grains (3e-4 d),
``bead_mass_ratio`` keeps the beads' inertia at the same fraction of a grain's mass
(never below their true mass), ``lift_froude`` the lift at the same sqrt(g d) Froude
number. Runs, one after the other on one rank (each with its own pour): a paper-size
column at mu = 0.3, B = 0.166 J, S_i = 1 d, seed 1, for glass with standard numerics,
light grains with standard numerics, and light grains with the physical knobs. Prints
and writes dt, its limiting element, steps, CPU seconds (robust to other load) and
H_f/H_i.

    python benchmarks/light_grains.py        # writes results/benchmarks/light_grains.json
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from _output import write

from elastogranular import config, record, runner

PHYSICAL = {"max_overlap": 3.0e-4, "bead_mass_ratio": 0.04, "lift_froude": 0.595}
CASES = {
    "glass, standard": {"rho_g": 2500.0},
    "light, standard": {"rho_g": 70.0},
    "light, physical knobs": {"rho_g": 70.0, **PHYSICAL},
}


def main() -> int:
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, values in CASES.items():
            p = config.resolve({"preset": "standard"},
                               {"mu": 0.3, "B": 0.166, "S_i": 1.0, "seed": 1, **values})
            path = runner.run_scene(p, Path(tmp) / name.replace(" ", "_").replace(",", ""),
                                    progress=lambda s: None)
            ds = record.read(path)
            rows[name] = {"dt": float(ds["dt"]), "limited_by": ds.attrs.get("dt_limited_by", ""),
                          "E_g_scale": p["E_g_scale"], "bead_mass_scale": p["bead_mass_scale"],
                          "lift_speed": p["lift_speed"], "steps": int(ds["steps"]),
                          "cpu_seconds": float(ds["cpu_seconds"]),
                          "wall_seconds": float(ds["wall_time"]),
                          "pour_steps": float(ds["pour_steps"]),
                          "pour_cpu_seconds": float(ds["pour_cpu_seconds"]),
                          "H_f_over_H_i": float(ds["H_f_over_H_i"]), "status": ds.attrs["status"]}
            r = rows[name]
            print(f"{name}: dt {r['dt']:.3g} s ({r['limited_by']}), E_g_scale "
                  f"{r['E_g_scale']:.3g}, bead_mass_scale {r['bead_mass_scale']:.3g}, "
                  f"{r['steps']:,} steps + pour {r['pour_steps']:,.0f}, "
                  f"{r['cpu_seconds'] + r['pour_cpu_seconds']:.0f} CPU-s with its pour, "
                  f"H_f/H_i {r['H_f_over_H_i']:.3f} ({r['status']})", flush=True)
    print(write("light_grains", [{"case": k, **v, "physical_knobs": PHYSICAL}
                                 for k, v in rows.items()]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

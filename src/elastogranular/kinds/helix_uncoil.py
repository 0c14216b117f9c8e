"""A helix column uncoiled turn by turn (the paper's Fig. 5c, claim (iii): "when the helix
was uncoiled ... it collapsed layer-by-layer"): once the column stands, its helix's turns
are released one at a time from the top (scene helix, uncoil_turns), the column settling
after each. Per release: the height before it, the height it loses (in pitches), and the
tension of the turn that comes off; with the height's time series."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import xarray as xr

from .. import params, record
from ..collect import dataset_provenance, record_rows
from . import Figure, Kind, block_schema, mu_list, numbers, overrides, seeds, spacings


def releases(ds: xr.Dataset) -> tuple[np.ndarray, np.ndarray]:
    """(start times [s] of the release phases, the simulated end), from a record."""
    starts = json.loads(ds.attrs["phase_start_times"])
    t = [starts[k] for k in sorted((k for k in starts if k.startswith("release")),
                                   key=lambda k: int(k[len("release"):]))]
    return np.array(t, float), float(starts.get("done", ds["time"].values[-1]))


def height_at(ds: xr.Dataset, t: np.ndarray) -> np.ndarray:
    """The column top [m] at times ``t``: the last sample at or before each."""
    ts, H = ds["time"].values, ds["H_top"].values
    k = np.clip(np.searchsorted(ts, t, side="right") - 1, 0, len(ts) - 1)
    return H[k]


def uncoil_rows(ds: xr.Dataset) -> dict:
    """One uncoiling record's releases: times, heights before and after each (the next
    release's start, or the end), the height each lost in pitches, and the mean tension of
    the turn each released (the top turn left as it began)."""
    t, end = releases(ds)
    H_before = height_at(ds, t)
    H_after = height_at(ds, np.append(t[1:], end))
    P = float(ds["pitch"])
    tension = ds["release_turn_tension"].values
    n = int(ds["n_turns"])
    top = [n - 1 - j for j in range(len(t))]  # release j takes turn n - j (molecule id)
    return {"t": t, "H_before": H_before, "H_after": H_after,
            "drop_over_pitch": (H_before - H_after) / P,
            "tension": np.array([tension[j, top[j]] for j in range(len(t))])}


def helix_uncoil(paths: list[str | Path], cfg: dict | None = None) -> xr.Dataset:
    recs = [record.read(p) for p in paths]
    rows = record_rows(recs)
    per = [uncoil_rows(ds) if ds.attrs["status"] == "ok" else None for ds in recs]
    n, nr = len(recs), max((len(r["t"]) for r in per if r), default=0)
    nt = max((ds.sizes.get("time", 0) for ds in recs), default=0)

    def grid(key):
        out = np.full((n, nr), np.nan)
        for k, r in enumerate(per):
            if r:
                out[k, :len(r[key])] = r[key]
        return out

    def scalar(name):
        return np.array([float(ds[name]) if name in ds else np.nan for ds in recs])

    t_ser, H_ser = np.full((n, nt), np.nan), np.full((n, nt), np.nan)
    for k, ds in enumerate(recs):
        if "H_top" in ds:
            m = ds.sizes["time"]
            t_ser[k, :m], H_ser[k, :m] = ds["time"].values, ds["H_top"].values
    d = np.array([r["d"] for r in rows])
    one = {"units": "1"}
    out = xr.Dataset(
        {"mu": ("run", [r["mu"] for r in rows], {**one, "long_name": "mu_s"}),
         "B": ("run", [r["B"] for r in rows], {"units": "J", "long_name": "helix B"}),
         "pitch_over_d": ("run", [r["S_i"] for r in rows], {**one, "long_name": "helix "
                                                            "pitch / d (the scene's S_i)"}),
         "seed": ("run", [r["seed"] for r in rows], {**one, "long_name": "seed"}),
         "status": ("run", [str(ds.attrs["status"]) for ds in recs], {"long_name": "status"}),
         "n_turns": ("run", scalar("n_turns"), {**one, "long_name": "helix turns"}),
         "turns_released": ("run", scalar("turns_released"), {**one, "long_name":
                                                             "turns released, top first"}),
         "H_i_over_d": ("run", scalar("H_i") / d, {**one, "long_name": "initial height / d"}),
         "H_settled_over_H_i": ("run", scalar("H_settled_over_H_i"), {
             **one, "long_name": "column top once it stood (before the first release) / H_i"}),
         "H_f_over_H_i": ("run", scalar("H_f_over_H_i"), {**one, "long_name":
                                                         "final height / H_i"}),
         "cpu_seconds": ("run", scalar("cpu_seconds"), {"units": "s", "long_name": "CPU"}),
         "release_time": (("run", "release"), grid("t"), {
             "units": "s", "long_name": "simulated time the release began"}),
         "H_before_over_d": (("run", "release"), grid("H_before") / d[:, None], {
             **one, "long_name": "column top as the release began / d"}),
         "drop_over_pitch": (("run", "release"), grid("drop_over_pitch"), {
             **one, "long_name": "height lost after the release (to the next one) / pitch"}),
         "released_turn_tension": (("run", "release"), grid("tension"), {
             "units": "N", "long_name": "mean bond tension of the turn released, as it "
                                        "came off (EA as simulated)"}),
         "time": (("run", "tick"), t_ser, {"units": "s", "long_name": "simulated time"}),
         "H_top_over_d": (("run", "tick"), H_ser / d[:, None], {
             **one, "long_name": "column top on the footprint / d"})},
        coords={"run": ("run", [r["run_id"] for r in rows])})
    return dataset_provenance(out, recs, cfg)


def summary(ds) -> list[str]:
    out = []
    for k in range(ds.sizes["run"]):
        x = ds.isel(run=k)
        drops = x["drop_over_pitch"].values
        drops = drops[np.isfinite(drops)]
        out.append(f"{str(x.run.values)}: {int(x.turns_released)} of {int(x.n_turns)} turns "
                   f"released; height lost a release {np.round(drops, 2).tolist()} pitches; "
                   f"H_f/H_i {float(x.H_f_over_H_i):.3f}")
    return out


def plan(cfg: dict, name: str, block: dict) -> list[dict]:
    """Its runs (the side-study plan); an uncoiling needs turns to release."""
    from .. import study

    turns = {**cfg.get("scene", {}), **block.get("scene", {})}.get("uncoil_turns", 0)
    if int(turns) <= 0:
        p = params.ALL["uncoil_turns"]
        raise params.ParameterError(
            f"scenes.{name}.scene.uncoil_turns = {turns}: an uncoiling releases turns; "
            f"allowed: 1 <= uncoil_turns <= {p.hi:g}")
    return study.side_runs(cfg, name, block)


CAPTION_HELIX_UNCOIL = """\
A helix column uncoiled turn by turn (the paper's Fig. 5c): once the column stands, its
helix's top turn is released, the column settles, then the next. Left: the column top /
d against time (ticks: releases). Right: the height lost after each release, cumulative,
in pitches, against the turns released; the diagonal is one layer a turn (layer by
layer). mu = {{ snakemake.config["scenes"]["helix_uncoil"]["mu"] }}, pitch
{{ snakemake.config["scenes"]["helix_uncoil"]["S_i"] }} d, seeds
{{ snakemake.config["scenes"]["helix_uncoil"]["seeds"] }}.
"""

CAPTION_HELIX_UNCOIL_SNAPSHOTS = """\
One helix column (the first run of the helix_uncoil grid) as it is uncoiled: side views
just before a few of its releases and at the end, with the column top / d (grains sand,
the helix red; frames every
{{ snakemake.config["scenes"]["helix_uncoil"]["numerics"]["dump_every"] }} s).
"""

CAPTION_HELIX_UNCOIL_ANIMATION = """\
The same helix column uncoiled turn by turn, from just before its first release to the
end (a frame every
{{ snakemake.config["scenes"]["helix_uncoil"]["numerics"]["dump_every"] }} s).
"""

SCHEMA = block_schema(
    "a helix column uncoiled turn by turn (the paper's Fig. 5c): height lost per turn "
    "released", ["mu", "B", "S_i", "seeds"],
    {"mu": mu_list("sliding friction coefficients [1]"),
     "B": numbers("the helix's bending coefficients [J] (EI = B h)", exclusive=True),
     "S_i": spacings("the helix's pitches [d]"), "seeds": seeds(), **overrides()})

KIND = Kind(
    name="helix_uncoil", scene="helix", collect="helix_uncoil", prefix="helix_uncoil/",
    order=61, outputs=("helix_uncoil.nc",),
    figures={"helix_uncoil": Figure({"data": "helix_uncoil.nc"}, CAPTION_HELIX_UNCOIL),
             "helix_uncoil_snapshots": Figure({}, CAPTION_HELIX_UNCOIL_SNAPSHOTS,
                                              records=True, trajectory=True),
             "helix_uncoil_animation": Figure({}, CAPTION_HELIX_UNCOIL_ANIMATION,
                                              records=True, trajectory=True,
                                              formats=("gif",))},
    schema=SCHEMA, dataset=helix_uncoil, summary=summary, plan=plan,
    titles={"helix_uncoil.nc": "elastogranular helix column uncoiled turn by turn"},
)

"""The side studies' collectors, registered once: each kind (study_kinds.Study.collect)
names the function that turns its records into a dataset and the summary the CLI prints.
The CLI's ``collect`` choices and the workflow's collect rules loop over COLLECTORS."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import xarray as xr

from . import collect, compression_data


@dataclass(frozen=True)
class Collector:
    collect: Callable[[list, dict], xr.Dataset]  # (record paths, config) -> dataset
    summary: Callable[[xr.Dataset], list[str]]  # what the CLI prints about it


def _repose(ds) -> list[str]:
    out = []
    for mu in ds["mu"].values:
        x = ds.sel(mu=mu)
        out.append(f"mu={mu:.3f}: repose angle {float(x.repose_angle_mean):.1f} deg "
                   f"(seeds {', '.join(f'{v:.1f}' for v in x.repose_angle.values)}), "
                   f"arctan mu = {float(x.arctan_mu):.1f} deg")
    return out


def _loop_bending(ds) -> list[str]:
    out = []
    for v in ds["variable"].values:
        x = ds.sel(variable=v)
        out.append(f"{v}: slope {float(x.slope):.2f} +- {float(x.slope_sigma):.2f} (of the "
                   f"max: {float(x.slope_of_max):.2f} +- {float(x.slope_of_max_sigma):.2f}; "
                   f"without the saddle: {float(x.slope_of_local):.2f} +- "
                   f"{float(x.slope_of_local_sigma):.2f}), model {float(x.model_slope):g}")
    return out


def _ring(ds) -> list[str]:
    return [f"ring: max |Delta/l sim / elastica - 1| = "
            f"{100 * ds.attrs['max_abs_relative_error']:.2f} % over F l^2/EI "
            f"{float(ds.F_l2_over_EI.min()):.3g}..{float(ds.F_l2_over_EI.max()):.3g}"]


def _compression(ds) -> list[str]:
    out = []
    for k in range(ds.sizes["run"]):
        x = ds.isel(run=k)
        kind = "rigid rings" if int(x.rigid) else f"B {float(x.B):g} J"
        mode = (str(x.failure_mode.attrs["flag_meanings"]).split()[int(x.failure_mode)]
                if int(x.failure_mode) >= 0 else "-")
        out.append(f"{str(x.run.values)} ({kind}): peak {float(x.peak_stress):.4g} Pa"
                   f"{' (bound)' if float(x.peak_is_bound) == 1 else ''} at strain "
                   f"{float(x.strain_at_peak):.3f}, {mode}, {str(x.status.values)}")
    return out


def _pedestal(ds) -> list[str]:
    out = []
    for k in range(ds.sizes["run"]):
        x = ds.isel(run=k)
        out.append(f"{str(x.run.values)}: final spacing mean "
                   f"{float(x.spacing_mean_over_d):.3f} d, median "
                   f"{float(x.spacing_median_over_d):.3f} d, {int(x.n_removed)} grains fell "
                   f"off, H_f/H_i {float(x.H_f_over_H_i):.3f}")
    return out


COLLECTORS: dict[str, Collector] = {
    "repose": Collector(collect.repose, _repose),
    "ring": Collector(lambda paths, cfg: collect.ring(paths[0], cfg), _ring),
    "pedestal": Collector(collect.pedestal, _pedestal),
    "loop_bending": Collector(collect.loop_bending, _loop_bending),
    "compression": Collector(compression_data.compression, _compression),
}

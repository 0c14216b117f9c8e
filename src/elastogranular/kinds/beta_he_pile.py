"""The β_he sweep's pile: the pile scene with the sweep's grains (its block's scene:, e.g.
glass density over the authors' other values), whose angle of repose the sweep's fit joins
(fit.measured_alpha: [beta_he_sweep]). Its dataset is the pile's, in the sweep's folder."""

from . import Kind
from .pile import SCHEMA, repose, summary

KIND = Kind(
    name="beta_he_pile", scene="pile", collect="repose_beta_he", prefix="beta_he_sweep/pile/",
    order=55, outputs=("beta_he_sweep/repose.nc",),
    schema={**SCHEMA, "description": "the pile with the beta_he sweep's grains (its scene:): "
            "the sweep's measured angle of repose"},
    dataset=repose, summary=summary, more_seeds=True,
)

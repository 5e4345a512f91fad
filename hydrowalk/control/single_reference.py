"""``!SingleReference``: the baseline of ``!ReferenceCombiner``: one reference controller, no blending.

The same outputs as the combiner (``reference_angles``, ``swing_foot_reference``,
``reference_weights`` = [1]) from the standard reference alone (the scenario's first
``controllers`` entry), whatever the target speed and liquid height: what
``!PoseTargets`` and the foot placement do without a combiner. Swapping
``combiner: !ReferenceCombiner {}`` for ``combiner: !SingleReference {}`` is the ablation.
"""

import dataclasses

import numpy as np

from hydrowalk.build_context import BuildContext
from hydrowalk.control.reference import CompiledReference, scenario_reference
from hydrowalk.control.reference_combiner import BlendedReferenceSystem
from hydrowalk.control.reference_set import ReferenceGrid
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class SingleReference:
    """One reference controller for every speed and liquid height (baseline of the combiner)."""

    reference: str = ""
    """Reference controller file; empty = the scenario's first ``controllers`` entry. Default empty."""
    period: float = 1e-3
    """Update period of the (constant) weight state [s]. Default 1e-3."""


def make_single_reference(config: SingleReference, ctx: BuildContext) -> BlendedReferenceSystem:
    ref = CompiledReference(scenario_reference(ctx, override=config.reference))
    grid = ReferenceGrid(np.zeros(1), np.zeros(1), [[ref]], [[]])
    return BlendedReferenceSystem(ctx.plant, ctx.model, ref, grid, config.period, skeleton=ctx.skeleton)


REGISTRY.add(SingleReference, make_single_reference)

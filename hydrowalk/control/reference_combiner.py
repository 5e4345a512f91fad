"""``!ReferenceCombiner``: square-law blend of the reference controllers over speed and liquid height (paper 5.1).

The variants (``controllers/walk_v*_h*.yaml``, see ``hydrowalk.control.reference_set``)
lie on a full grid of target speeds V_i and liquid heights H_j. At each step end (the
gait_phase step event) the block reads the target sagittal speed V_d and the liquid
height under the character H (``surface_height_at_root``, 0 without a liquid block) and
stores the weights of the paper's square law in its discrete state:

    R = ((V_d - V_i) / (V_{i+1} - V_i))^2 for V_i <= V_d <= V_{i+1};  R_0 = 0, R_n = 1 outside
    f = f_i (1 - R) + f_{i+1} R

applied over speed and over height (four cells, weights (1-Rv)(1-Rh), Rv(1-Rh), ...).
Every tick it evaluates the (up to four) weighted variants at the current phase, with
their balance feedback, and outputs the blended component angles of the standard's
trajectories (``reference_angles``, consumed by ``!PoseTargets``) and the blended
swing-foot trajectory (``swing_foot_reference`` = [h(phi), s(phi), h(phi + dt/T),
s(phi + dt/T)], consumed by ``!ImmersedIpm``), plus the weights (``reference_weights``,
speeds major). Gains and the step time stay the standard's.

With ``drag_height_exponent`` p > 0 the height the weights are read at is, above
``drag_height_base`` H0, the water height of the same drag: H0 + (H - H0) (rho mu / 1000)^p for
H > H0 (H itself below it, in water or without ``liquid_state``, which is read at the step end),
rho the liquid's density [kg/m^3] and mu its viscosity factor. The variants were optimized in
water, and the liquid's drag on the immersed body goes with rho mu (docs/LIQUID.md) as with the
immersed height, so a thick liquid over the knee is walked with the gaits made for deeper water.
Below H0 the shallow variants lift the swing foot out of the liquid, which its depth decides, not
its drag. In water the weights are the paper's (docs/ROBUSTNESS.md#deep-thick-and-fast-the-stance-load-swings-with-the-swing-legs-drag).

The baseline is ``!SingleReference`` (single_reference.py): the same outputs from the
standard reference alone.
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from hydrowalk._jit import njit
from hydrowalk.build_context import BuildContext
from hydrowalk.control.gait_phase import GAIT_PHASE_SIZE
from hydrowalk.control.immersed_ipm import SWING_FOOT_REFERENCE_SIZE
from hydrowalk.control.pose_targets import stance_frame, stance_frame_values
from hydrowalk.control.reference import CompiledReference, ReferenceStack, scenario_reference
from hydrowalk.control.reference.blending import blend_component_angles
from hydrowalk.control.reference_set import ReferenceGrid, find_variant_files, grid_weights, load_grid
from hydrowalk.control.sensors import SensorLayout
from hydrowalk.control.skeleton import Skeleton, clamp
from hydrowalk.errors import ConfigError
from hydrowalk.ports import ConnectedInputs
from hydrowalk.registry import REGISTRY


@dataclasses.dataclass
class ReferenceCombiner:
    """Square-law blend of the two nearest reference controllers over target speed and liquid height."""

    pattern: str = "walk_v*_h*"
    """Variant files: controllers/<pattern>.yaml (shell pattern on the file stem). Default walk_v*_h*."""
    reference: str = ""
    """The standard controller the variants modify; empty = the scenario's first ``controllers`` entry. Default empty."""
    directory: str = ""
    """Folder holding the variant files; empty = ``controllers/`` beside the diagram, else the shipped ones. Default empty."""
    period: float = 1e-3
    """Update period of the weights' state [s] (match GaitPhase). Default 1e-3."""
    drag_height_exponent: float = 0.0
    """p of the blend's height H0 + (H - H0) (rho mu / 1000)^p, the water height of the same drag [-];
    0 = the liquid height itself, the paper (docs/ROBUSTNESS.md). Default 0."""
    drag_height_base: float = 0.25
    """H0: the liquid height below which the blend reads the height itself, whatever the liquid [m].
    Default 0.25 (the shallow variants' height, whose swing foot clears the liquid)."""


class BlendedReferenceSystem(ConnectedInputs, LeafSystem):
    """Blended component angles and swing-foot trajectory of a grid of references.

    .. pydrake_system::

        name: ReferenceCombiner
        input_ports:
        - sensors
        - gait_phase
        - target
        - surface_height_at_root (optional)
        - liquid_state (optional)
        output_ports:
        - reference_angles
        - swing_foot_reference
        - reference_weights
    """

    optional_inputs = frozenset({"surface_height_at_root", "target", "liquid_state"})

    def __init__(
        self,
        plant,
        model,
        standard: CompiledReference,
        grid: ReferenceGrid,
        period: float = 1e-3,
        skeleton: Skeleton | None = None,
        drag_height_exponent: float = 0.0,
        drag_height_base: float = 0.25,
    ) -> None:
        super().__init__()
        self._drag_exponent = drag_height_exponent
        self._drag_base = drag_height_base
        sk = self.skeleton = skeleton or Skeleton(plant, model)
        self.standard = standard
        self.grid = grid
        self._flat = [c for row in grid.compiled for c in row]
        self._n = len(self._flat)
        self._stack = ReferenceStack(self._flat)
        self._T = standard.step_time
        self._sl = SensorLayout(sk.n_bodies)
        self._feet = np.array(sk.foot_bodies, dtype=np.int64)
        self._sensors = self.DeclareVectorInputPort("sensors", self._sl.size)
        self._phase = self.DeclareVectorInputPort("gait_phase", GAIT_PHASE_SIZE)
        self._target = self.DeclareVectorInputPort("target", 3)
        self._height = self.DeclareVectorInputPort("surface_height_at_root", 1)
        self._liquid = self.DeclareVectorInputPort("liquid_state", 3)
        # State: the weights (n cells) and a valid flag.
        self.DeclareDiscreteState(np.zeros(self._n + 1))
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update)
        inputs = {
            self._sensors.ticket(),
            self._phase.ticket(),
            self._target.ticket(),
            self._height.ticket(),
            self._liquid.ticket(),
            self.xd_ticket(),
        }
        self.DeclareVectorOutputPort("reference_angles", max(standard.n_components, 1), self._calc_angles, prerequisites_of_calc=inputs)
        self.DeclareVectorOutputPort("swing_foot_reference", SWING_FOOT_REFERENCE_SIZE, self._calc_swing, prerequisites_of_calc=inputs)
        self.DeclareVectorOutputPort("reference_weights", self._n, self._calc_weights, prerequisites_of_calc=inputs)

    def weights_for(self, speed: float, height: float) -> np.ndarray:
        return grid_weights(speed, height, self.grid.speeds, self.grid.heights).ravel()

    def blend_height(self, height: float, liquid_state: np.ndarray | None) -> float:
        """The height the weights are read at: H0 + (H - H0) (rho mu / 1000)^p above H0 (module docstring)."""
        if self._drag_exponent == 0.0 or liquid_state is None or height <= self._drag_base:
            return height
        factor = float(liquid_state[1]) * float(liquid_state[2]) / 1000.0
        if factor == 1.0 or not factor > 0.0:
            return height  # water: the paper's height, to the last bit
        return self._drag_base + (height - self._drag_base) * factor**self._drag_exponent

    def _conditions(self, context: Context) -> tuple[float, float]:
        speed = float(self._target.Eval(context)[0]) if self.has_input(self._target, context) else 0.0
        height = float(self._height.Eval(context)[0]) if self.has_input(self._height, context) else 0.0
        if self._drag_exponent != 0.0 and self.has_input(self._liquid, context):
            height = self.blend_height(height, self._liquid.Eval(context))
        return speed, height

    def current_weights(self, context: Context, gait_phase: np.ndarray | None = None) -> np.ndarray:
        """The weights of this step: the state's, or those of the conditions now at a step's first
        tick (``gait_phase``: its value, when the caller has read it)."""
        x = context.get_discrete_state(0).get_value()
        if x[-1] > 0.5 and (self._phase.Eval(context) if gait_phase is None else gait_phase)[3] < 0.5:
            return x[:-1]
        return self.weights_for(*self._conditions(context))

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        x = context.get_discrete_state(0).get_value()
        if x[-1] < 0.5 or self._phase.Eval(context)[3] > 0.5:
            discrete_state.set_value(0, np.concatenate([self.weights_for(*self._conditions(context)), [1.0]]))

    def blend_angles(self, weights: np.ndarray, sensors: np.ndarray, gait_phase: np.ndarray) -> np.ndarray:
        sv = self._sl.unpack(sensors)
        stance = round(float(gait_phase[0]))
        phi = clamp(gait_phase[1], 0.0, 1.0)
        _, d, v, _ = stance_frame(sv, self.skeleton, stance)
        return self._stack.blend_angles(weights, phi, d, v)

    def blend_swing(self, weights: np.ndarray, gait_phase: np.ndarray) -> np.ndarray:
        phi = clamp(gait_phase[1], 0.0, 1.0)
        return self._stack.blend_swing(weights, phi, min(phi + 1e-3 / self._T, 1.0))

    def warm_up(self, context: Context) -> None:
        """Load the kernels of the outputs for the weights read from the state within a step, which
        are read-only (a kernel of its own for numba), so that their first use (a step's second
        tick) does not fall inside a run's timed loop."""
        gp = self._phase.Eval(context)
        weights = self.current_weights(context, gp).copy()
        weights.setflags(write=False)
        if self._stack.n_components:
            self._blend_angles_into(self._sensors.Eval(context), gp, weights, np.zeros(self._stack.n_components))
        self.blend_swing(weights, gp)

    def _blend_angles_into(self, sensors: np.ndarray, gp: np.ndarray, weights: np.ndarray, out: np.ndarray) -> None:
        # The tables one by one: numba unboxes the arrays of a tuple argument slower than the same arrays on their own.
        blend_angles_from_sensors(sensors, self._sl.n, gp, weights, self.skeleton.root_body, self._feet, *self._stack.angle_tables, out)

    def _calc_angles(self, context: Context, output: BasicVector) -> None:
        gp = self._phase.Eval(context)
        if not self._stack.n_components:
            output.SetFromVector(np.zeros(1))
            return
        out = output.get_mutable_value()
        out.fill(0.0)
        self._blend_angles_into(self._sensors.Eval(context), gp, self.current_weights(context, gp), out)

    def _calc_swing(self, context: Context, output: BasicVector) -> None:
        gp = self._phase.Eval(context)
        output.SetFromVector(self.blend_swing(self.current_weights(context, gp), gp))

    def _calc_weights(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self.current_weights(context))


@njit
def blend_angles_from_sensors(
    sensors: np.ndarray,
    n: int,
    gait_phase: np.ndarray,
    weights: np.ndarray,
    root: int,
    feet: np.ndarray,
    kx: np.ndarray,
    kcoef: np.ndarray,
    kx0: np.ndarray,
    kinv: np.ndarray,
    vx: np.ndarray,
    vlin: np.ndarray,
    vx0: np.ndarray,
    vinv: np.ndarray,
    fb: np.ndarray,
    fb_axis: np.ndarray,
    fb_lim: np.ndarray,
    out: np.ndarray,
) -> None:
    """``out`` (zeroed) += ``BlendedReferenceSystem.blend_angles`` from the ``sensors`` vector of n
    bodies: d and v of ``stance_frame_values`` at the stance foot (``feet``: left, right) and
    ``blend_component_angles`` of the stack's tables (``ReferenceStack.angle_tables``, kx to fb_lim) at the clamped phase."""
    stance = round(gait_phase[0])
    phi = gait_phase[1]
    phi = 0.0 if phi < 0.0 else 1.0 if phi > 1.0 else phi
    R = sensors[9 * root : 9 * root + 9].reshape(3, 3)
    o_foot, o = 9 * n + 3 * feet[stance], 18 * n
    _, _, d0, d1, _, v0, v1, _ = stance_frame_values(R, sensors[o_foot : o_foot + 3], sensors[o : o + 3], sensors[o + 3 : o + 6], stance)
    tables = (kx, kcoef, kx0, kinv, vx, vlin, vx0, vinv, fb, fb_axis, fb_lim)
    blend_component_angles(weights, phi, d0, d1, v0, v1, tables, out)


def make_reference_combiner(config: ReferenceCombiner, ctx: BuildContext) -> BlendedReferenceSystem:
    from pathlib import Path

    where = f"{ctx.source}: blocks.{ctx.slot}"
    standard_ref = scenario_reference(ctx, override=config.reference)
    if config.directory:
        files = find_variant_files(config.pattern, Path(config.directory))
    else:
        source_dir = Path(getattr(ctx.scenario, "source", "") or ".").parent / "controllers"
        files = find_variant_files(config.pattern, source_dir if source_dir.is_dir() else None)
        if not files:
            files = find_variant_files(config.pattern)
    grid = load_grid(standard_ref, files, f"{where}.pattern {config.pattern!r}")
    if not (math.isfinite(config.drag_height_exponent) and config.drag_height_exponent >= 0.0):
        raise ConfigError(f"{where}.drag_height_exponent: {config.drag_height_exponent}; allowed: >= 0 (0: the liquid height, the paper)")
    if not (math.isfinite(config.drag_height_base) and config.drag_height_base >= 0.0):
        raise ConfigError(f"{where}.drag_height_base: {config.drag_height_base}; allowed: a height >= 0 [m]")
    return BlendedReferenceSystem(
        ctx.plant,
        ctx.model,
        CompiledReference(standard_ref),
        grid,
        config.period,
        skeleton=ctx.skeleton,
        drag_height_exponent=config.drag_height_exponent,
        drag_height_base=config.drag_height_base,
    )


REGISTRY.add(ReferenceCombiner, make_reference_combiner)

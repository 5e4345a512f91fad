"""Build one registered block alone, the way the diagram builder makes it, for FixValue / Eval tests."""

import dataclasses
from pathlib import Path

import numpy as np
from pydrake.multibody.plant import AddMultibodyPlant
from pydrake.systems.framework import DiagramBuilder, System

from hydrowalk.build_context import BuildContext
from hydrowalk.builder import add_scene
from hydrowalk.control.reference import FEEDBACK_AXES
from hydrowalk.control.sensors import sensors_from_plant
from hydrowalk.control.skeleton import Skeleton
from hydrowalk.environment import Environment, load_environment
from hydrowalk.model.character import load_character
from hydrowalk.model.plant import add_character
from hydrowalk.model.poses import pose_positions
from hydrowalk.registry import REGISTRY
from hydrowalk.scenario import Scenario

ROOT = Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "controllers" / "bip_walk_simbicon.yaml"


@dataclasses.dataclass
class Alone:
    """A block built by its registered factory, with the plant it was built against."""

    system: System
    plant: object
    model: object
    plant_context: object
    keep: tuple = ()

    def context(self):
        return self.system.CreateDefaultContext()

    def fix(self, context, **values) -> None:
        for name, value in values.items():
            self.system.GetInputPort(name).FixValue(context, np.asarray(value, float))

    def eval(self, context, port: str) -> np.ndarray:
        return np.array(self.system.GetOutputPort(port).Eval(context), copy=True)

    def latch(self, context) -> None:
        """Run the block's periodic update once (its output then reads the latched state)."""
        state = self.system.EvalUniquePeriodicDiscreteUpdate(context)
        for i in range(state.num_groups()):
            context.SetDiscreteState(i, state.get_vector(i).CopyToVector())

    def ports(self) -> tuple[list[str], list[str]]:
        s = self.system
        return [s.get_input_port(i).get_name() for i in range(s.num_input_ports())], [
            s.get_output_port(i).get_name() for i in range(s.num_output_ports())
        ]


def environment(name: str = "dry") -> Environment:
    return Environment(name="dry") if name == "dry" else load_environment(ROOT / "environments" / f"{name}.yaml")


def build_alone(config, env: Environment | None = None, scenario: Scenario | None = None, meshcat=None) -> Alone:
    """Make ``config``'s block with its registered factory against a Bip plant in ``env``."""
    env = env or Environment(name="dry")
    scenario = scenario or Scenario(controllers=[str(REFERENCE)])
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(scenario.plant, builder)
    model = add_character(plant, load_character(), scene_graph)
    add_scene(plant, env)
    plant.Finalize()
    ctx = BuildContext(builder, plant, scene_graph, model, env, scenario, meshcat, "block", "test.yaml", Skeleton(plant, model))
    system = REGISTRY.for_config(config).factory(config, ctx)
    # The plant and scene graph alone, so that the plant's contact results can be evaluated.
    diagram = builder.Build()
    root = diagram.CreateDefaultContext()
    return Alone(system, plant, model, plant.GetMyMutableContextFromRoot(root), (diagram, root))


def pose_plant(alone: Alone, pose: str = "walking", q_extra: np.ndarray | None = None, v: np.ndarray | None = None, height: float = 1.0):
    """Put the plant in ``pose`` with the pelvis at ``height``; optional joint offsets and velocities."""
    plant, ctx = alone.plant, alone.plant_context
    q = pose_positions(plant, alone.model, pose)
    q[4:7] = [0.0, 0.0, height]
    if q_extra is not None:
        q[7:] += q_extra
    plant.SetPositions(ctx, q)
    plant.SetVelocities(ctx, np.zeros(plant.num_velocities()) if v is None else v)
    return ctx


def sensors_of(alone: Alone, skeleton, **kwargs) -> np.ndarray:
    return sensors_from_plant(alone.plant, alone.plant_context, skeleton, **kwargs)


def hermite_catmull_rom(knots, t: float) -> float:
    """Cartwheel-3d's Catmull-Rom written out as cubic Hermite segments: values held outside the
    knots, end tangents from repeating the end knots, tangent (p2 - p0) / 2 on the unit segment."""
    k = np.asarray(knots, float)
    x, y = k[:, 0], k[:, 1]
    if len(x) == 1 or t <= x[0]:
        return float(y[0])
    if t >= x[-1]:
        return float(y[-1])
    i = int(np.searchsorted(x, t, side="right") - 1)
    p0, p1, p2, p3 = y[max(i - 1, 0)], y[i], y[i + 1], y[min(i + 2, len(y) - 1)]
    s = (t - x[i]) / (x[i + 1] - x[i])
    m1, m2 = 0.5 * (p2 - p0), 0.5 * (p3 - p1)
    return float(p1 * (2 * s**3 - 3 * s**2 + 1) + m1 * (s**3 - 2 * s**2 + s) + p2 * (-2 * s**3 + 3 * s**2) + m2 * (s**3 - s**2))


def body_rotation(alone: Alone, name: str) -> np.ndarray:
    return alone.plant.EvalBodyPoseInWorld(alone.plant_context, alone.model.bodies[name]).rotation().matrix()


def body_position(alone: Alone, name: str) -> np.ndarray:
    return alone.plant.EvalBodyPoseInWorld(alone.plant_context, alone.model.bodies[name]).translation()


def chain_force_by_finite_differences(alone: Alone, joint: str, chain: dict[str, float], F: np.ndarray, foot: str, eps: float = 1e-6) -> np.ndarray:
    """Generalized forces on ``joint``'s velocities that realise force F at the point
    sum_b w_b p_b (weights ``chain``, bodies by name) with ``foot`` held fixed: the rate of that
    point relative to the foot per unit joint velocity, dotted with F (both in the foot frame)."""
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    q0 = plant.GetPositions(pc).copy()

    def point() -> tuple[np.ndarray, np.ndarray]:
        X_WF = plant.EvalBodyPoseInWorld(pc, model.bodies[foot])
        c = sum(w * (X_WF.inverse() @ plant.EvalBodyPoseInWorld(pc, model.bodies[b]).translation()) for b, w in chain.items())
        return c, X_WF.rotation().matrix()

    out = []
    sl = model.velocity_slice(joint)
    for k in range(sl.start, sl.stop):
        v = np.zeros(plant.num_velocities())
        v[k] = 1.0
        plant.SetPositions(pc, q0)
        _, R_WF = point()
        qdot = plant.MapVelocityToQDot(pc, v)
        plant.SetPositions(pc, q0 + eps * qdot)
        up, _ = point()
        plant.SetPositions(pc, q0 - eps * qdot)
        down, _ = point()
        out.append((up - down) / (2 * eps) @ (R_WF.T @ F))
    plant.SetPositions(pc, q0)
    return np.array(out)


def expected_angles(ref, phi: float, d: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Every component of the reference file in file order: spline x speed scale + cd d + cv v (clamped)."""
    out = []
    for t in ref.trajectories:
        for c in t.components:
            base = hermite_catmull_rom(c.knots, phi)
            if c.v_scale:
                vs = np.asarray(c.v_scale, float)
                base *= float(np.interp(v[0], vs[:, 0], vs[:, 1]))
            f = c.feedback
            if f is not None:
                a = FEEDBACK_AXES.index(f.axis)
                base += f.cd * np.clip(d[a], *f.d_limits) + f.cv * np.clip(v[a], *f.v_limits)
            out.append(base)
    return np.array(out)

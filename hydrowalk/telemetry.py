"""``Telemetry``: samples the run for metrics and plots, and ends it on a fall.

Every ``period`` seconds it reads the plant state and whatever optional signals the
diagram provides, appends one row per channel (always: time, COM and its velocity, pelvis
position and heading, feet positions, joint positions and velocities, and per foot the ground's
vertical load ``foot_load`` [N], its centre of pressure ``foot_cop`` (world x, y; NaN when
unloaded) [m] and the friction force ``foot_friction`` (world x, y) [N]), and checks the run: a NaN or
infinite state, or a ball joint near its singular pitch, ends the run as
``diverged``; the pelvis below the fall height, or a body other than the feet
touching the ground, ends it as ``fell``. It stops the simulation by returning
``EventStatus.ReachedTermination`` from its publish event.
"""

import dataclasses
import math

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import ContactResults, MultibodyPlant
from pydrake.systems.framework import Context, EventStatus, LeafSystem

from hydrowalk.model.plant import CharacterModel
from hydrowalk.ports import ConnectedInputs

SINGULAR_PITCH_MARGIN = 0.15
"""A ball joint's |pitch| above pi/2 minus this margin counts as diverged [rad]."""

OPTIONAL_VECTOR_INPUTS: dict[str, str] = {
    "applied_generalized_force": "joint torques sent to the plant [N m]",
    "buoyancy_force": "per-body buoyancy, world frame [N]",
    "drag_force": "per-body drag, world frame [N]",
    "drag_power": "total drag power [W]",
    "surface_height_at_root": "liquid height under the pelvis [m]",
    "target": "targets: sagittal speed, coronal speed, step width [m/s, m/s, m]",
    "speed_offset": "step-integral speed offsets of !VirtualForce: sagittal, coronal [m/s]",
    "gait_phase": "stance (0 left, 1 right), phase, step index, step event",
    "recovery": "1 while a recovery step is running",
    "learned_velocity_curves": "learned target-velocity key points (sagittal, coronal), offsets K_off, Delta_avg [m/s]",
    "foot_placement_state": "falling phase (IPM driving the swing foot), Delta_s sagittal, coronal [-, m, m]",
    "joint_targets": "PoseTargets' joint targets (q, v, ...) for the objective's desired accelerations",
    "drag_torque_about_parent": "per-body drag torque about the parent joint [N m] (objective f_drag)",
    "ipm_offset": "adaptive foot-placement offset Delta [m] (objective R_ipm_alt)",
}


@dataclasses.dataclass
class RunStatus:
    status: str = "ok"
    """ok, fell, launched, diverged, error or interrupted."""
    reason: str = ""
    time: float | None = None
    """When the run ended early [s]."""


class Telemetry(ConnectedInputs, LeafSystem):
    """Logs and fall detection.

    .. pydrake_system::

        name: Telemetry
        input_ports:
        - state
        - contact_results
        - applied_generalized_force (optional)
        - buoyancy_force (optional)
        - drag_force (optional)
        - drag_power (optional)
        - surface_height_at_root (optional)
        - target (optional)
        - gait_phase (optional)
        - recovery (optional)
        - joint_targets (optional)
        - drag_torque_about_parent (optional)
        - ipm_offset (optional)
    """

    optional_inputs = frozenset(OPTIONAL_VECTOR_INPUTS)

    def __init__(
        self,
        plant: MultibodyPlant,
        model: CharacterModel,
        period: float,
        fall_height: float,
        vector_sizes: dict[str, int],
        launch_height: float = math.inf,
        launch_foot_height: float = math.inf,
    ) -> None:
        super().__init__()
        self.set_name("telemetry")
        self._plant = plant
        self._model = model
        self._plant_context = plant.CreateDefaultContext()
        self._nx = plant.num_positions() + plant.num_velocities()
        self._fall_height = fall_height
        self._launch_height = launch_height
        self._launch_foot_height = launch_foot_height
        self._state = self.DeclareVectorInputPort("state", self._nx)
        self._contacts = self.DeclareAbstractInputPort("contact_results", AbstractValue.Make(ContactResults()))
        self._vector_inputs = {}
        for name in OPTIONAL_VECTOR_INPUTS:
            if name in vector_sizes:
                self._vector_inputs[name] = self.DeclareVectorInputPort(name, vector_sizes[name])
        self.DeclarePeriodicPublishEvent(period, 0.0, self._sample)
        self._pelvis = model.root
        self._feet = [model.bodies[n] for n in ("l_foot", "r_foot")]
        foot_names = set(model.spec.feet)
        self._foot_side = {
            model.bodies[n].index(): side
            for side, pair in enumerate((("l_foot", "l_toes"), ("r_foot", "r_toes")))
            for n in pair
            if n in model.bodies
        }
        self._banned_bodies = {b.index() for n, b in model.bodies.items() if n not in foot_names}
        self._world = plant.world_body().index()
        balls = [j for j in model.spec.joints if j.type == "ball"]
        self._ball_pitch = np.array([model.position_slice(j.name).start + 1 for j in balls], dtype=int)
        self._ball_names = [j.name for j in balls]
        self._instances = [model.instance]
        nq = plant.num_positions()
        first_joint = min(model.velocity_slice(j.name).start for j in model.spec.joints)
        self._joint_v = slice(nq + first_joint, nq + first_joint + model.spec.num_joint_dofs)
        first_q = min(model.position_slice(j.name).start for j in model.spec.joints)
        self._joint_q = slice(first_q, first_q + model.spec.num_joint_dofs)
        self.status = RunStatus()
        self.rows: dict[str, list] = {}

    def reset(self) -> None:
        self.status = RunStatus()
        self.rows = {}

    def _log(self, key: str, value) -> None:
        self.rows.setdefault(key, []).append(value)

    def _sample(self, context: Context) -> EventStatus:
        t = context.get_time()
        x = self._state.Eval(context)
        if not np.all(np.isfinite(x)):
            return self._end(t, "diverged", "the plant state holds NaN or infinite values")
        plant, pc = self._plant, self._plant_context
        plant.SetPositionsAndVelocities(pc, x)
        com = plant.CalcCenterOfMassPositionInWorld(pc, self._instances)
        com_v = plant.CalcCenterOfMassTranslationalVelocityInWorld(pc, self._instances)
        X_pelvis = plant.EvalBodyPoseInWorld(pc, self._pelvis)
        R = X_pelvis.rotation().matrix()
        heading = math.atan2(R[1, 0], R[0, 0])
        self._log("time", t)
        self._log("com", com.copy())
        self._log("com_velocity", com_v.copy())
        self._log("pelvis", X_pelvis.translation().copy())
        self._log("heading", heading)
        self._log("feet", np.array([plant.EvalBodyPoseInWorld(pc, f).translation() for f in self._feet]))
        self._log("joint_positions", x[self._joint_q].copy())
        self._log("joint_velocities", x[self._joint_v].copy())
        for name, port in self._vector_inputs.items():
            if self.has_input(port, context):
                self._log(name, port.Eval(context).copy())
        # Every channel gets this sample's row before any check below ends the run.
        contacts: ContactResults = self._contacts.Eval(context)
        # Per foot (foot + toes, left then right): vertical load, its centre of pressure (world x, y)
        # and the horizontal friction force, so that a run's logs show a sole on its edge.
        load, moment, friction = np.zeros(2), np.zeros((2, 2)), np.zeros((2, 2))
        banned = ""
        for i in range(contacts.num_point_pair_contacts()):
            info = contacts.point_pair_contact_info(i)
            a, b = info.bodyA_index(), info.bodyB_index()
            if (a == self._world and b in self._banned_bodies) or (b == self._world and a in self._banned_bodies):
                banned = banned or plant.get_body(b if a == self._world else a).name()
            side, sign = self._foot_side.get(b, -1), 1.0  # the force is on body B
            if side < 0:
                side, sign = self._foot_side.get(a, -1), -1.0
            if side >= 0:
                f, p = sign * info.contact_force(), info.contact_point()
                load[side] += f[2]
                moment[side] += f[2] * p[:2]
                friction[side] += f[:2]
        cop = np.where(load[:, None] > 1e-9, moment / np.maximum(load, 1e-9)[:, None], np.nan)
        self._log("foot_load", load)
        self._log("foot_cop", cop)
        self._log("foot_friction", friction)
        if self._ball_pitch.size:
            pitches = np.abs(x[self._ball_pitch])
            k = int(np.argmax(pitches))
            if pitches[k] > math.pi / 2 - SINGULAR_PITCH_MARGIN:
                return self._end(
                    t, "diverged", f"ball joint {self._ball_names[k]} reached pitch {pitches[k]:.2f} rad, near its singularity"
                )
        if X_pelvis.translation()[2] < self._fall_height:
            return self._end(t, "fell", f"pelvis at {X_pelvis.translation()[2]:.2f} m, below {self._fall_height} m")
        if banned:
            return self._end(t, "fell", f"{banned} touched the ground")
        lowest_foot = min(p[2] for p in self.rows["feet"][-1])
        if lowest_foot > self._launch_foot_height:
            return self._end(
                t,
                "launched",
                f"both feet above {self._launch_foot_height} m (the lower at {lowest_foot:.2f} m): the body left the ground"
                " (buoyancy above its weight, or thrown)",
            )
        if X_pelvis.translation()[2] > self._launch_height:
            return self._end(
                t,
                "launched",
                f"pelvis at {X_pelvis.translation()[2]:.2f} m, above {self._launch_height} m: the body left the ground"
                " (buoyancy above its weight, or thrown)",
            )
        return EventStatus.Succeeded()

    def _end(self, t: float, status: str, reason: str) -> EventStatus:
        if self.status.status == "ok":
            self.status = RunStatus(status, reason, t)
        return EventStatus.ReachedTermination(self, f"{status}: {reason}")

    def arrays(self) -> dict[str, np.ndarray]:
        return {k: np.asarray(v) for k, v in self.rows.items()}

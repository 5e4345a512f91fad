"""``FollowCamera``: keeps the walking character in view in Meshcat, live and in recordings.

Meshcat's camera looks at a fixed point, and its orbit control re-aims it at that point on
every frame, so moving the camera itself does not follow anything. This system moves the
scene instead: it translates Meshcat's ``/drake`` folder (everything hydrowalk draws) by
minus the pelvis's horizontal position, so the character stays where the camera looks and
the floor, pool and water slide past. The translation is set with its simulated time, so a
recording (``hydrowalk run --record``, ``Save replay``) replays the same view. The camera sits
inside the pool's walls, in front of the character and to its right, above the highest water
the live page offers: the legs and the water line are in view, never hidden behind a wall.
"""

import math

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import Meshcat
from pydrake.math import RigidTransform
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.framework import Context, EventStatus, LeafSystem

from hydrowalk.environment import Environment

ROOT = "/drake"
"""Meshcat folder of everything the diagram draws."""
CAMERA_DISTANCE = 3.4
"""Horizontal distance of the camera from the character [m]."""
CAMERA_HEIGHT = 1.6
"""Camera height above the floor [m]."""
LOOK_AT = np.array([0.3, 0.0, 0.55])
"""Point the camera looks at, relative to the pelvis's ground projection [m]."""


def camera_position(environment: Environment) -> np.ndarray:
    """The camera's position relative to the character: front right, inside the pool's walls [m]."""
    pool = environment.pool
    side = min(2.4, 0.5 * pool.width - 0.25) if pool.enabled else 2.4
    side = max(side, 0.0)
    ahead = math.sqrt(max(CAMERA_DISTANCE**2 - side**2, 1.0))
    return np.array([ahead, -side, CAMERA_HEIGHT])


class FollowCamera(LeafSystem):
    """Translates Meshcat's scene so that the character stays in the camera's view.

    .. pydrake_system::

        name: FollowCamera
        input_ports:
        - body_poses

    ``body_poses`` is the plant's output of that name; the system follows body ``pelvis``'s
    x exactly and its y through a first-order lag of ``lateral_time_constant`` (the pelvis
    sways sideways every step). ``enabled`` (attribute) pauses following; ``reset()`` makes
    the next publish jump to the pelvis again.
    """

    def __init__(
        self,
        meshcat: Meshcat,
        pelvis: BodyIndex,
        environment: Environment,
        period: float = 1.0 / 32.0,
        lateral_time_constant: float = 1.0,
    ) -> None:
        LeafSystem.__init__(self)
        self._meshcat = meshcat
        self._pelvis = int(pelvis)
        self._tau = float(lateral_time_constant)
        self.enabled = True
        """Follow the character (False: the scene stays where it is and the user orbits freely)."""
        self._y: float | None = None
        self._time = -math.inf
        self._poses = self.DeclareAbstractInputPort("body_poses", AbstractValue.Make([RigidTransform()]))
        self.DeclareInitializationPublishEvent(self._publish)
        self.DeclarePeriodicPublishEvent(period, 0.0, self._publish)
        self.DeclareForcedPublishEvent(self._publish)
        meshcat.SetCameraPose(camera_position(environment), LOOK_AT)

    def reset(self) -> None:
        """Forget the lag's state: the next publish centres the character at once."""
        self._y = None
        self._time = -math.inf

    def _publish(self, context: Context) -> EventStatus:
        if not self.enabled:
            return EventStatus.Succeeded()
        p = self._poses.Eval(context)[self._pelvis].translation()
        t = context.get_time()
        if not np.all(np.isfinite(p)):
            return EventStatus.Succeeded()
        if self._y is None or t < self._time:
            self._y = float(p[1])
        else:
            self._y += (1.0 - math.exp(-(t - self._time) / self._tau)) * (float(p[1]) - self._y)
        self._time = t
        self._meshcat.SetTransform(ROOT, RigidTransform([-float(p[0]), -self._y, 0.0]), time_in_recording=t)
        return EventStatus.Succeeded()

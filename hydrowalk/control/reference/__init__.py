"""Reference controllers (``controllers/*.yaml``): the project's own gait format.

A reference controller describes one step of a walk, written for **left stance**
(stance leg = left, swing leg = right); the right-stance step is its mirror image
through the sagittal plane (see ``mirror_rotations``). Full documentation with an
example: docs/CONTROL.md. Schema (all angles in rad, phases in [0, 1], Drake axes:
x forward, y left, z up):

- ``step_time`` T [s]; the phase is phi = t / T since the last foot strike.
- ``gains``: per joint (``root`` = the pelvis orientation) ``kp`` [N m/rad], ``kd``
  [N m s/rad] and ``scale`` (per-axis factor on the PD torque, child-body frame).
- ``trajectories``: per *role* (``root``, ``pelvis_torso``, ``torso_head``,
  ``stance_hip``, ``swing_hip``, ``stance_knee``, ...), a list of rotation components
  about fixed axes, each with (phi, angle) knots interpolated by Catmull-Rom splines
  (Cartwheel-3d's variant: tangents (p2 - p0) / 2 on the normalised segment, values
  held outside the knots), optional linear balance feedback (angle += cd d + cv v, d
  and v the COM position relative to the stance foot and the COM velocity along the
  character frame's sagittal or coronal axis) and an optional piecewise-linear scale
  of the base angle over the sagittal COM speed. Components compose in order: the
  later one is applied last, R = R_n ... R_2 R_1. ``frame: character`` targets are
  orientations of the child body in the character (heading) frame; ``frame: local``
  targets are rotations of the child relative to its parent.
- ``swing_foot``: the user-specified swing-foot trajectory: ``height`` knots (ankle
  lift above its flat-foot height [m]) and ``horizontal`` knots (fraction of the way
  from the lift-off position to the foot-placement target).

``CompiledReference`` flattens a file into padded numpy arrays so evaluation at a
phase is vectorized, and so a combiner or optimizer can blend or perturb knot values
(``knot_values``) without touching the structure. ``ReferenceStack`` stacks several
references of one structure (the combiner's grid) so a weighted blend of all of them
is one compiled call; scalar-phase evaluation runs in numba kernels.

The package is split by layer: ``schema`` (the file format, its checks and loading),
``hydrowalk.control.catmull_rom`` (the spline kernels), ``blending`` (compiled references,
stacks of them and their numba kernels) and ``build`` (finding a diagram's reference
controller for a block factory). Everything is importable from here.
"""

from hydrowalk.control.catmull_rom import KnotTable, catmull_rom
from hydrowalk.control.reference.blending import MIRROR, CompiledReference, ReferenceStack, compose_roles, mirror_rotations
from hydrowalk.control.reference.build import scenario_reference, scenario_reference_path
from hydrowalk.control.reference.schema import (
    FEEDBACK_AXES,
    FRAMES,
    GAIN_KEYS,
    ROLE_JOINTS_LEFT_STANCE,
    ROLES,
    Component,
    Feedback,
    Gains,
    JointTrajectory,
    ReferenceController,
    SwingFoot,
    load_reference,
    role_joint,
    validate_reference,
)

__all__ = [
    "FEEDBACK_AXES",
    "FRAMES",
    "GAIN_KEYS",
    "MIRROR",
    "ROLES",
    "ROLE_JOINTS_LEFT_STANCE",
    "CompiledReference",
    "Component",
    "Feedback",
    "Gains",
    "JointTrajectory",
    "KnotTable",
    "ReferenceController",
    "ReferenceStack",
    "SwingFoot",
    "catmull_rom",
    "compose_roles",
    "load_reference",
    "mirror_rotations",
    "role_joint",
    "scenario_reference",
    "scenario_reference_path",
    "validate_reference",
]

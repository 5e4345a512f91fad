"""Compiled references: a reference controller as flat arrays, stacks of them, and the blending kernels.

``CompiledReference`` flattens a file into padded numpy arrays so evaluation at a phase is
vectorized, and so a combiner or optimizer can blend or perturb knot values
(``knot_values``) without touching the structure. ``ReferenceStack`` stacks several
references of one structure (the combiner's grid) so a weighted blend of all of them is one
compiled call; scalar-phase evaluation runs in numba kernels over ``catmull_rom``'s tables.
"""

import numpy as np

from hydrowalk._jit import njit
from hydrowalk.control.catmull_rom import KnotTable, catmull_rom_row, linear_row
from hydrowalk.control.reference.schema import FEEDBACK_AXES, FRAMES, ROLES, ReferenceController
from hydrowalk.control.rotations import axis_angle_to_matrix3, matmul3

MIRROR = np.diag([1.0, -1.0, 1.0])


def mirror_rotations(R: np.ndarray) -> np.ndarray:
    """Mirror rotations (n, 3, 3) through the sagittal (x-z) plane: M R M, M = diag(1, -1, 1).
    A rotation vector (wx, wy, wz) becomes (-wx, wy, -wz)."""
    return MIRROR @ R @ MIRROR


class CompiledReference:
    """A reference controller as flat arrays: evaluate all roles at a phase at once.

    The arrays are fixed at construction (the compiled evaluation keeps its own stack of
    them): to change knot values, compile a new one from the modified ``ReferenceController``.
    """

    def __init__(self, ref: ReferenceController) -> None:
        from hydrowalk.control.skeleton import axis_angle_to_matrix  # noqa: F401  (import check)

        self.ref = ref
        self.step_time = float(ref.step_time)
        comps, role_of, axes, fb, fb_axis, fb_lim, vs_curves, has_vs = [], [], [], [], [], [], [], []
        self.frame = np.zeros(len(ROLES), dtype=int)
        self.frame[ROLES.index("root")] = 1
        strength_curves = [np.array([[0.0, 1.0]]) for _ in ROLES]
        for t in ref.trajectories:
            r = ROLES.index(t.joint)
            if t.joint != "root":
                self.frame[r] = FRAMES.index(t.frame)
            if t.strength:
                strength_curves[r] = np.asarray(t.strength, float)
            for c in t.components:
                comps.append(np.asarray(c.knots, float))
                role_of.append(r)
                axes.append(np.asarray(c.axis, float) / np.linalg.norm(c.axis))
                f = c.feedback
                fb.append([f.cd, f.cv] if f else [0.0, 0.0])
                fb_axis.append(FEEDBACK_AXES.index(f.axis) if f else 0)
                fb_lim.append([*f.d_limits, *f.v_limits] if f else [-10.0, 10.0, -10.0, 10.0])
                vs_curves.append(np.asarray(c.v_scale, float) if c.v_scale else np.array([[0.0, 1.0]]))
                has_vs.append(bool(c.v_scale))
        self.n_components = len(comps)
        self.knots = KnotTable(comps)
        self.role_of = np.array(role_of, dtype=int)
        self.axes = np.array(axes, float).reshape(-1, 3)
        self.fb = np.array(fb, float).reshape(-1, 2)
        self.fb_axis = np.array(fb_axis, dtype=int)
        self.fb_lim = np.array(fb_lim, float).reshape(-1, 4)
        self.v_scale = KnotTable(vs_curves)
        self.strength = KnotTable(strength_curves)
        # comp_slot[role, k]: k-th component of the role (index into components), -1 if none.
        per_role = [[i for i, r in enumerate(role_of) if r == role] for role in range(len(ROLES))]
        depth = max((len(p) for p in per_role), default=0)
        self.comp_slot = np.full((len(ROLES), max(depth, 1)), -1, dtype=int)
        for role, idx in enumerate(per_role):
            self.comp_slot[role, : len(idx)] = idx
        self.has_trajectory = np.array([len(p) > 0 for p in per_role])
        self.swing_height = KnotTable([np.asarray(ref.swing_foot.height, float)])
        self.swing_horizontal = KnotTable([np.asarray(ref.swing_foot.horizontal, float)])

        self._stack = ReferenceStack([self])
        self._one = np.ones(1)

    def component_angles(self, phi: float, d: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Angle of every component at phase ``phi`` with left-stance d, v (sagittal, coronal)."""
        return self._stack.blend_angles(self._one, phi, d, v)

    def role_rotations(self, phi: float, d: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(n_roles, 3, 3) target rotations of every role, written for left stance."""
        return self.compose(self.component_angles(phi, d, v))

    def compose(self, angles: np.ndarray) -> np.ndarray:
        """(n_roles, 3, 3) role rotations from component ``angles``: R = R_n ... R_1 per role."""
        out = np.empty((len(ROLES), 3, 3))
        compose_roles(self.axes, np.ascontiguousarray(angles, dtype=float), self.comp_slot, out)
        return out

    def strengths(self, phi: float) -> np.ndarray:
        return self.strength.catmull_rom(phi)

    def knot_values(self) -> np.ndarray:
        """All component knot values, flattened in file order (for blending or optimizing)."""
        return (
            np.concatenate([self.knots.y[i, : self.knots.count[i]] for i in range(self.n_components)]) if self.n_components else np.zeros(0)
        )


class ReferenceStack:
    """Several compiled references of one structure (a combiner's grid) as one set of padded arrays.

    Row ``k * n_components + c`` of ``knots`` / ``v_scale`` is component c of reference k;
    rows 2k, 2k + 1 of ``swing`` are reference k's swing-foot height and horizontal curves.
    A weighted blend of all references is then one kernel call.
    """

    def __init__(self, refs: list["CompiledReference"]) -> None:
        n = refs[0].n_components
        self.n_refs, self.n_components = len(refs), n

        def curves(table: KnotTable) -> list[np.ndarray]:
            return [np.column_stack([table.x[i, : table.count[i]], table.y[i, : table.count[i]]]) for i in range(len(table.count))]

        self.knots = KnotTable([c for r in refs for c in curves(r.knots)])
        self.v_scale = KnotTable([c for r in refs for c in curves(r.v_scale)])
        self.swing = KnotTable([c for r in refs for c in curves(r.swing_height) + curves(r.swing_horizontal)])
        self.fb = np.ascontiguousarray(np.concatenate([r.fb for r in refs]).reshape(-1, 2))
        self.fb_axis = np.concatenate([r.fb_axis for r in refs]).astype(np.int64)
        self.fb_lim = np.ascontiguousarray(np.concatenate([r.fb_lim for r in refs]).reshape(-1, 4))
        k, vs = self.knots, self.v_scale
        self.angle_tables = (k.x, k.coef, k.x0, k.inv_span, vs.x, vs.lin, vs.x0, vs.inv_span, self.fb, self.fb_axis, self.fb_lim)
        """What ``blend_component_angles`` reads of the stack, one argument: the knot and v-scale tables and the feedback arrays."""

    def blend_angles(self, weights: np.ndarray, phi: float, d: np.ndarray, v: np.ndarray) -> np.ndarray:
        """sum_k w_k (component angles of reference k at ``phi`` with left-stance d, v)."""
        out = np.zeros(self.n_components)
        blend_component_angles(weights, float(phi), float(d[0]), float(d[1]), float(v[0]), float(v[1]), self.angle_tables, out)
        return out

    def blend_swing(self, weights: np.ndarray, phi0: float, phi1: float) -> np.ndarray:
        """sum_k w_k [h_k(phi0), s_k(phi0), h_k(phi1), s_k(phi1)] (swing height h, horizontal fraction s)."""
        out = np.zeros(4)
        t = self.swing
        blend_swing_curves(weights, float(phi0), float(phi1), t.x, t.coef, t.x0, t.inv_span, out)
        return out


@njit
def blend_component_angles(
    weights: np.ndarray,
    phi: float,
    d0: float,
    d1: float,
    v0: float,
    v1: float,
    tables: tuple,
    out: np.ndarray,
) -> None:
    """``out`` += sum over references k with w_k > 0 of w_k (base angle x v-scale + cd d + cv v), per
    component; ``tables`` = ``ReferenceStack.angle_tables``."""
    kx, kcoef, kx0, kinv, vx, vlin, vx0, vinv, fb, fb_axis, fb_lim = tables
    n = out.shape[0]
    for k in range(weights.shape[0]):
        if not weights[k] > 0.0:
            continue
        for c in range(n):
            i = k * n + c
            base = catmull_rom_row(kx, kcoef, kx0, kinv, i, phi) * linear_row(vx, vlin, vx0, vinv, i, v0)
            d = d0 if fb_axis[i] == 0 else d1
            v = v0 if fb_axis[i] == 0 else v1
            dd = min(max(d, fb_lim[i, 0]), fb_lim[i, 1])
            vv = min(max(v, fb_lim[i, 2]), fb_lim[i, 3])
            out[c] += weights[k] * (base + fb[i, 0] * dd + fb[i, 1] * vv)


@njit
def blend_swing_curves(
    weights: np.ndarray, phi0: float, phi1: float, x: np.ndarray, coef: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, out: np.ndarray
) -> None:
    for k in range(weights.shape[0]):
        if not weights[k] > 0.0:
            continue
        w = weights[k]
        out[0] += w * catmull_rom_row(x, coef, x0, inv_span, 2 * k, phi0)
        out[1] += w * catmull_rom_row(x, coef, x0, inv_span, 2 * k + 1, phi0)
        out[2] += w * catmull_rom_row(x, coef, x0, inv_span, 2 * k, phi1)
        out[3] += w * catmull_rom_row(x, coef, x0, inv_span, 2 * k + 1, phi1)


@njit
def compose_roles(axes: np.ndarray, angles: np.ndarray, comp_slot: np.ndarray, out: np.ndarray) -> None:
    """``out`` (n_roles, 3, 3): per role the product R_n ... R_1 of its components' rotations
    (``comp_slot[role, k]`` = k-th component, -1 = none), each about ``axes[c]`` by ``angles[c]``."""
    Rc = np.empty((max(axes.shape[0], 1), 3, 3))
    for c in range(axes.shape[0]):
        axis_angle_to_matrix3(axes[c, 0] * angles[c], axes[c, 1] * angles[c], axes[c, 2] * angles[c], Rc[c])
    tmp = np.empty((3, 3))
    for r in range(comp_slot.shape[0]):
        R = out[r]
        R[:, :] = 0.0
        R[0, 0] = R[1, 1] = R[2, 2] = 1.0
        for k in range(comp_slot.shape[1]):
            c = comp_slot[r, k]
            if c >= 0:
                matmul3(Rc[c], R, tmp)
                R[:, :] = tmp

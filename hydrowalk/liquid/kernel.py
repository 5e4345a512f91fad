"""The per-step liquid kernel: buoyancy and drag on every body from packed arrays.

One call computes everything for all bodies; there are no Python objects inside, so
numba compiles it (``hydrowalk.liquid._jit``). What it does per body:

1. Bounding-sphere test against the surface over the sphere's x-extent and the floor:
   a body wholly above the surface (or below the floor) is skipped.
2. Buoyancy: the horizontal plane at the surface height under the body origin, seen
   in body coordinates (normal = third row of R, the world's up in the body), cuts
   every shape exactly (``immersion``; a mesh is one packed row per triangle); the part
   below the floor z = 0 is removed the same way. F_B = -rho V g at the centre of buoyancy M / V.
3. Drag: in body coordinates, for each surface element with centre c, normal n and area a
   (precomputed, stored as c and a n), u = V + W x c is its velocity relative to the
   liquid. An element is wet when its world height is in [0, h(x)), and only elements
   facing the flow (n . u > 0) see drag:
   F = -1/2 rho Cd mu a (n . u) u  (that is 1/2 rho |u|^2 A_n Cd mu against u, with
   A_n = a max(0, n . u / |u|), and no square root). With w = a (n . u) the sums over a
   body need only S0 = sum w, S1 = sum w c and S2 = sum w c c^T:
   F = -k (S0 V + W x S1),  tau_Bo = -k (S1 x V + W tr(S2) - S2 W).
"""

import math

import numpy as np

from hydrowalk.liquid._jit import HAVE_NUMBA, njit, njit_inline, njit_reassociating
from hydrowalk.liquid.immersion import shape_cut

STEP_SIZE = 13
"""Per-step parameters: 0 profile offset, 1 density, 2 viscosity, 3 drag coefficient, 4:7 current
(world), 7:10 gravity vector (world), 10 buoyancy on (1/0), 11 drag on (1/0), 12 unused."""
BODY_SIZE = 8
"""Per-body constants: 0:3 bounding-sphere centre (body frame), 3 its radius, 4:7 parent joint
origin (body frame)."""
ELEMENT_ROWS = 6
"""Per-element constants, one row each (structure of arrays, so the loops vectorize), body
frame: 0:3 centre c, 3:6 outward unit normal times the element's area, a n."""
OUT_SIZE = 24
"""Per-body results (world frame): 0:3 total torque about the body origin, 3:6 total force,
6 immersed volume, 7:10 buoyancy force, 10:13 drag force, 13:16 drag torque about the parent
joint origin, 16:19 centre of buoyancy (the body origin when dry), 19 drag power (relative to
the liquid), 20 surface height under the body origin, 21 1 when any force acts, 22:24 unused."""


@njit
def surface_at(x: float, profile: np.ndarray, offset: float) -> float:
    """Surface height above the floor at world x (piecewise-linear profile, clamped at the ends)."""
    count = profile.shape[0]
    if x <= profile[0, 0] or count == 1:
        base = profile[0, 1]
    elif x >= profile[count - 1, 0]:
        base = profile[count - 1, 1]
    else:
        k = 1
        while profile[k, 0] < x:
            k += 1
        x0, h0, x1, h1 = profile[k - 1, 0], profile[k - 1, 1], profile[k, 0], profile[k, 1]
        base = h0 + (h1 - h0) * (x - x0) / (x1 - x0)
    return max(0.0, base + offset)


@njit
def surface_range(x_lo: float, x_hi: float, profile: np.ndarray, offset: float) -> tuple[float, float]:
    """Lowest and highest surface over [x_lo, x_hi] (ends and the knots between them)."""
    a = surface_at(x_lo, profile, offset)
    b = surface_at(x_hi, profile, offset)
    lo, hi = min(a, b), max(a, b)
    for k in range(profile.shape[0]):
        if x_lo < profile[k, 0] < x_hi:
            h = max(0.0, profile[k, 1] + offset)
            lo, hi = min(lo, h), max(hi, h)
    return lo, hi


@njit
def inputs_finite(poses: np.ndarray, velocities: np.ndarray) -> bool:
    for value in poses.flat:
        if not math.isfinite(value):
            return False
    for value in velocities.flat:
        if not math.isfinite(value):
            return False
    return True


@njit_inline
def _flux(elements: np.ndarray, e: int, motion: tuple) -> float:
    """Element ``e``'s velocity relative to the liquid, u = V + W x c, against its area-scaled normal.

    ``motion`` = (Vx, Vy, Vz, Wx, Wy, Wz): the body origin's velocity relative to the liquid and
    the body's angular velocity, body frame."""
    vx, vy, vz, wx, wy, wz = motion
    c0, c1, c2 = elements[0, e], elements[1, e], elements[2, e]
    u0 = vx + wy * c2 - wz * c1
    u1 = vy + wz * c0 - wx * c2
    u2 = vz + wx * c1 - wy * c0
    return elements[3, e] * u0 + elements[4, e] * u1 + elements[5, e] * u2


@njit_inline
def _add_moments(s: tuple, w: float, c0: float, c1: float, c2: float) -> tuple:
    """The sums (S0, S1 x y z, S2 xx yy zz xy xz yz) with weight ``w`` at ``c`` added."""
    return (
        s[0] + w,
        s[1] + w * c0,
        s[2] + w * c1,
        s[3] + w * c2,
        s[4] + w * c0 * c0,
        s[5] + w * c1 * c1,
        s[6] + w * c2 * c2,
        s[7] + w * c0 * c1,
        s[8] + w * c0 * c2,
        s[9] + w * c1 * c2,
    )


@njit_reassociating
def _drag_sums_flat(
    elements: np.ndarray, first: int, last: int, motion: tuple, pz: float, r2: tuple, height: float, all_wet: bool
) -> tuple[float, float, float, float, float, float, float, float, float, float]:
    """Weighted sums S0, S1, S2 of the elements first..last-1 under a flat surface at ``height``
    (written without branches so the loop vectorizes); ``r2`` is the third row of R_WB."""
    r20, r21, r22 = r2
    s = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    for e in range(first, last):
        c0, c1, c2 = elements[0, e], elements[1, e], elements[2, e]
        w = max(_flux(elements, e, motion), 0.0)
        if not all_wet:
            z = pz + r20 * c0 + r21 * c1 + r22 * c2
            w = w if (z >= 0.0 and z < height) else 0.0
        s = _add_moments(s, w, c0, c1, c2)
    return s


if HAVE_NUMBA:
    # Load (or compile) the flat-surface sums for the argument types ``evaluate`` passes before
    # ``evaluate`` itself: compiled ``evaluate`` calls this standalone code, and so must cached
    # ``evaluate``, whose own copy of these sums was re-optimized and rounds differently
    # (docs/LIQUID.md, "Compiled and cached code").
    _drag_sums_flat(np.zeros((ELEMENT_ROWS, 0)), 0, 0, (0.0,) * 6, 0.0, (0.0,) * 3, 0.0, True)


@njit
def _drag_sums_profile(
    elements: np.ndarray, first: int, last: int, motion: tuple, px: float, pz: float, r0: tuple, r2: tuple, profile: np.ndarray, offset: float
) -> tuple[float, float, float, float, float, float, float, float, float, float]:
    """The same sums when the surface height varies along x: each element is tested at its own x."""
    r00, r01, r02 = r0
    r20, r21, r22 = r2
    s = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    for e in range(first, last):
        c0, c1, c2 = elements[0, e], elements[1, e], elements[2, e]
        z = pz + r20 * c0 + r21 * c1 + r22 * c2
        if z < 0.0 or z >= surface_at(px + r00 * c0 + r01 * c1 + r02 * c2, profile, offset):
            continue
        w = _flux(elements, e, motion)
        if w <= 0.0:
            continue
        s = _add_moments(s, w, c0, c1, c2)
    return s


@njit
def evaluate(
    poses: np.ndarray,
    velocities: np.ndarray,
    step: np.ndarray,
    profile: np.ndarray,
    bodies: np.ndarray,
    elements: np.ndarray,
    element_start: np.ndarray,
    shapes: np.ndarray,
    shape_start: np.ndarray,
    nodes: np.ndarray,
    weights: np.ndarray,
    out: np.ndarray,
) -> bool:
    """Fill ``out`` (nb x OUT_SIZE) for bodies with poses X_WB (nb x 3 x 4: R | p) and spatial
    velocities (nb x 6: omega, v of the body origin, world). Returns False, with ``out``
    zeroed, when a pose or velocity is not finite."""
    out[:] = 0.0
    if not inputs_finite(poses, velocities):
        return False
    offset, density, viscosity, drag_coefficient = step[0], step[1], step[2], step[3]
    k_drag = 0.5 * density * drag_coefficient * viscosity
    with_buoyancy = step[10] != 0.0
    with_drag = step[11] != 0.0 and k_drag != 0.0
    constant_surface = profile.shape[0] == 1
    for b in range(poses.shape[0]):
        r00, r01, r02, px = poses[b, 0, 0], poses[b, 0, 1], poses[b, 0, 2], poses[b, 0, 3]
        r10, r11, r12, py = poses[b, 1, 0], poses[b, 1, 1], poses[b, 1, 2], poses[b, 1, 3]
        r20, r21, r22, pz = poses[b, 2, 0], poses[b, 2, 1], poses[b, 2, 2], poses[b, 2, 3]
        h_body = surface_at(px, profile, offset)
        out[b, 20] = h_body
        out[b, 16], out[b, 17], out[b, 18] = px, py, pz
        sx, sy, sz = bodies[b, 0], bodies[b, 1], bodies[b, 2]
        radius = bodies[b, 3]
        cx = px + r00 * sx + r01 * sy + r02 * sz
        cz = pz + r20 * sx + r21 * sy + r22 * sz
        h_lo, h_hi = surface_range(cx - radius, cx + radius, profile, offset)
        if h_hi <= 0.0 or cz - radius >= h_hi or cz + radius <= 0.0:
            continue
        fx = fy = fz = tx = ty = tz = 0.0
        any_force = False
        if with_buoyancy and h_body > 0.0:
            d_surface = h_body - pz
            d_floor = -pz
            volume = mx = my = mz = 0.0
            for s in range(shape_start[b], shape_start[b + 1]):
                v1, x1, y1, z1 = shape_cut(shapes[s], r20, r21, r22, d_surface, nodes, weights)
                v0, x0, y0, z0 = shape_cut(shapes[s], r20, r21, r22, d_floor, nodes, weights)
                volume += v1 - v0
                mx += x1 - x0
                my += y1 - y0
                mz += z1 - z0
            if volume > 0.0:
                # Centre of buoyancy relative to the body origin, in world axes.
                lx, ly, lz = mx / volume, my / volume, mz / volume
                wx = r00 * lx + r01 * ly + r02 * lz
                wy = r10 * lx + r11 * ly + r12 * lz
                wz = r20 * lx + r21 * ly + r22 * lz
                bx, by, bz = -density * volume * step[7], -density * volume * step[8], -density * volume * step[9]
                out[b, 6] = volume
                out[b, 7], out[b, 8], out[b, 9] = bx, by, bz
                out[b, 16], out[b, 17], out[b, 18] = px + wx, py + wy, pz + wz
                fx, fy, fz = bx, by, bz
                tx, ty, tz = wy * bz - wz * by, wz * bx - wx * bz, wx * by - wy * bx
                any_force = True
        if with_drag:
            # Body-frame velocity of the origin relative to the liquid (V) and angular velocity (W).
            gx = velocities[b, 3] - step[4]
            gy = velocities[b, 4] - step[5]
            gz = velocities[b, 5] - step[6]
            vx = r00 * gx + r10 * gy + r20 * gz
            vy = r01 * gx + r11 * gy + r21 * gz
            vz = r02 * gx + r12 * gy + r22 * gz
            ox, oy, oz = velocities[b, 0], velocities[b, 1], velocities[b, 2]
            wx = r00 * ox + r10 * oy + r20 * oz
            wy = r01 * ox + r11 * oy + r21 * oz
            wz = r02 * ox + r12 * oy + r22 * oz
            all_wet = cz - radius >= 0.0 and cz + radius < h_lo
            motion, r2 = (vx, vy, vz, wx, wy, wz), (r20, r21, r22)
            first, last = element_start[b], element_start[b + 1]
            if all_wet or constant_surface:
                sums = _drag_sums_flat(elements, first, last, motion, pz, r2, h_body, all_wet)
            else:
                sums = _drag_sums_profile(elements, first, last, motion, px, pz, (r00, r01, r02), r2, profile, offset)
            s0, s1x, s1y, s1z, sxx, syy, szz, sxy, sxz, syz = sums
            if s0 > 0.0:
                # Body-frame drag force and torque about the body origin.
                dfx = -k_drag * (s0 * vx + wy * s1z - wz * s1y)
                dfy = -k_drag * (s0 * vy + wz * s1x - wx * s1z)
                dfz = -k_drag * (s0 * vz + wx * s1y - wy * s1x)
                trace = sxx + syy + szz
                dtx = -k_drag * (s1y * vz - s1z * vy + wx * trace - (sxx * wx + sxy * wy + sxz * wz))
                dty = -k_drag * (s1z * vx - s1x * vz + wy * trace - (sxy * wx + syy * wy + syz * wz))
                dtz = -k_drag * (s1x * vy - s1y * vx + wz * trace - (sxz * wx + syz * wy + szz * wz))
                out[b, 19] = dfx * vx + dfy * vy + dfz * vz + dtx * wx + dty * wy + dtz * wz
                wfx = r00 * dfx + r01 * dfy + r02 * dfz
                wfy = r10 * dfx + r11 * dfy + r12 * dfz
                wfz = r20 * dfx + r21 * dfy + r22 * dfz
                wtx = r00 * dtx + r01 * dty + r02 * dtz
                wty = r10 * dtx + r11 * dty + r12 * dtz
                wtz = r20 * dtx + r21 * dty + r22 * dtz
                out[b, 10], out[b, 11], out[b, 12] = wfx, wfy, wfz
                # Torque about the parent joint origin J: tau_J = tau_Bo - p_BoJ x F.
                jx, jy, jz = bodies[b, 4], bodies[b, 5], bodies[b, 6]
                qx = r00 * jx + r01 * jy + r02 * jz
                qy = r10 * jx + r11 * jy + r12 * jz
                qz = r20 * jx + r21 * jy + r22 * jz
                out[b, 13] = wtx - (qy * wfz - qz * wfy)
                out[b, 14] = wty - (qz * wfx - qx * wfz)
                out[b, 15] = wtz - (qx * wfy - qy * wfx)
                fx += wfx
                fy += wfy
                fz += wfz
                tx += wtx
                ty += wty
                tz += wtz
                any_force = True
        if any_force:
            out[b, 0], out[b, 1], out[b, 2] = tx, ty, tz
            out[b, 3], out[b, 4], out[b, 5] = fx, fy, fz
            out[b, 21] = 1.0
    return True

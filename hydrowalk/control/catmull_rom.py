"""Catmull-Rom splines: the one implementation every block and tool evaluates.

Cartwheel-3d's variant, used by the reference controllers (``controllers/*.yaml``) and the
learned velocity curves of ``!LearnedVelocityTuner``: on the segment between knots p1 and p2
(p0 before, p3 after; an end knot stands in for a missing neighbour) the curve is the
cubic Hermite polynomial in the normalised segment parameter s in [0, 1] with tangents
m1 = (p2 - p0) / 2 and m2 = (p3 - p1) / 2, both measured per segment (not per unit of
abscissa), and the value is held constant outside the knots:

    f(s) = c0 + s (c1 + s (c2 + s c3)),  c0 = p1, c1 = m1,
    c2 = -3 p1 - 2 m1 + 3 p2 - m2,  c3 = 2 p1 + m1 - 2 p2 + m2.

``segment_coefficients`` and ``horner`` are that formula (plain arithmetic: they take floats
or numpy arrays alike). ``KnotTable`` precomputes the coefficients of every segment of n
curves with arbitrary knots; its numba kernels (``catmull_rom_row`` and friends) evaluate
them at a scalar abscissa inside the blocks' own kernels. ``uniform_segment`` and
``catmull_rom_uniform`` evaluate curves whose k knots are uniformly spaced over [0, 1].
"""

import numpy as np

from hydrowalk._jit import njit


def segment_coefficients(p0, p1, p2, p3) -> tuple:
    """(c0, c1, c2, c3) of the segment from p1 to p2 (module docstring); floats or arrays."""
    m1, m2 = 0.5 * (p2 - p0), 0.5 * (p3 - p1)
    return p1, m1, -3 * p1 - 2 * m1 + 3 * p2 - m2, 2 * p1 + m1 - 2 * p2 + m2


def horner(c0, c1, c2, c3, s):
    """c0 + s (c1 + s (c2 + s c3)): the segment's value at parameter ``s``."""
    return c0 + s * (c1 + s * (c2 + s * c3))


def uniform_segment(phi: float, k: int) -> tuple[int, float]:
    """Segment i (from knot i to i + 1) and parameter s of ``phi`` (clamped to [0, 1]) on k uniform knots."""
    x = (0.0 if phi < 0.0 else 1.0 if phi > 1.0 else float(phi)) * (k - 1)
    i = min(int(x), k - 2)
    return i, x - i


def catmull_rom_uniform(values: np.ndarray, phi: float) -> np.ndarray:
    """Each row of ``values`` (k knots at uniformly spaced phases in [0, 1]) at ``phi``."""
    v = np.atleast_2d(values)
    k = v.shape[1]
    i, s = uniform_segment(phi, k)
    return horner(*segment_coefficients(v[:, max(i - 1, 0)], v[:, i], v[:, i + 1], v[:, min(i + 2, k - 1)]), s)


class KnotTable:
    """Padded knot arrays of n curves for vectorized evaluation at one abscissa.

    The Hermite cubic of every segment is precomputed (coefficients in the
    normalised segment parameter s), so an evaluation is one gather and a Horner step.
    """

    def __init__(self, curves: list[np.ndarray]) -> None:
        n = len(curves)
        K = max((len(c) for c in curves), default=1)
        self.count = np.array([len(c) for c in curves], dtype=int)
        self.x = np.full((n, K), np.inf)
        self.y = np.zeros((n, K))
        for i, c in enumerate(curves):
            self.x[i, : len(c)] = c[:, 0]
            self.y[i, : len(c)] = c[:, 1]
            self.y[i, len(c) :] = c[-1, 1] if len(c) else 0.0
        self.rows = np.arange(n)
        self.last = self.count - 1
        # Segment k of a curve spans knots k-1 .. k (k = 1 .. count-1); k = 0 and k = count
        # are the constant holds before the first and after the last knot.
        self.coef = np.zeros((n, K + 1, 4))  # value = c0 + s (c1 + s (c2 + s c3))
        self.x0 = np.zeros((n, K + 1))
        self.inv_span = np.zeros((n, K + 1))
        self.lin = np.zeros((n, K + 1, 2))  # linear: c0 + s c1
        for i, c in enumerate(curves):
            m = len(c)
            if m == 0:
                continue
            self.coef[i, 0, 0] = c[0, 1]
            self.coef[i, m:, 0] = c[-1, 1]
            self.lin[i, 0, 0] = c[0, 1]
            self.lin[i, m:, 0] = c[-1, 1]
            for k in range(1, m):
                p1, p2 = c[k - 1, 1], c[k, 1]
                p0 = c[k - 2, 1] if k >= 2 else p1
                p3 = c[k + 1, 1] if k + 1 < m else p2
                self.coef[i, k] = segment_coefficients(p0, p1, p2, p3)
                self.lin[i, k] = [p1, p2 - p1]
                self.x0[i, k] = c[k - 1, 0]
                self.inv_span[i, k] = 1.0 / (c[k, 0] - c[k - 1, 0])

    def _segment(self, t):
        t = np.asarray(t, float)
        seg = np.count_nonzero(self.x <= (t[:, None] if t.ndim else t), axis=1)
        s = (t - self.x0[self.rows, seg]) * self.inv_span[self.rows, seg]
        return seg, s

    def catmull_rom(self, t: np.ndarray | float) -> np.ndarray:
        """Values of every curve at ``t`` (scalar or (n,)): Cartwheel-3d's Catmull-Rom."""
        if len(self.rows) == 0:
            return np.zeros(0)
        if isinstance(t, (float, int)):
            out = np.empty(len(self.rows))
            catmull_rom_rows(self.x, self.coef, self.x0, self.inv_span, float(t), out)
            return out
        seg, s = self._segment(t)
        c = self.coef[self.rows, seg]
        return c[:, 0] + s * (c[:, 1] + s * (c[:, 2] + s * c[:, 3]))

    def linear(self, t: np.ndarray | float) -> np.ndarray:
        """Piecewise-linear values of every curve at ``t``, held outside the knots."""
        if len(self.rows) == 0:
            return np.zeros(0)
        if isinstance(t, (float, int)):
            out = np.empty(len(self.rows))
            linear_rows(self.x, self.lin, self.x0, self.inv_span, float(t), out)
            return out
        seg, s = self._segment(t)
        c = self.lin[self.rows, seg]
        return c[:, 0] + s * c[:, 1]


@njit
def _segment_of(x: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, i: int, t: float) -> tuple[int, float]:
    """Segment of curve ``i`` holding ``t`` (the count of its knots <= t) and the parameter s in it."""
    seg = 0
    for k in range(x.shape[1]):
        if x[i, k] <= t:
            seg += 1
    return seg, (t - x0[i, seg]) * inv_span[i, seg]


@njit
def catmull_rom_row(x: np.ndarray, coef: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, i: int, t: float) -> float:
    """``KnotTable.catmull_rom`` of curve ``i`` at scalar ``t`` (the table's arrays passed in)."""
    seg, s = _segment_of(x, x0, inv_span, i, t)
    c = coef[i, seg]
    return c[0] + s * (c[1] + s * (c[2] + s * c[3]))


@njit
def linear_row(x: np.ndarray, lin: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, i: int, t: float) -> float:
    """``KnotTable.linear`` of curve ``i`` at scalar ``t``."""
    seg, s = _segment_of(x, x0, inv_span, i, t)
    return lin[i, seg, 0] + s * lin[i, seg, 1]


@njit
def catmull_rom_rows(x: np.ndarray, coef: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, t: float, out: np.ndarray) -> None:
    for i in range(x.shape[0]):
        out[i] = catmull_rom_row(x, coef, x0, inv_span, i, t)


@njit
def linear_rows(x: np.ndarray, lin: np.ndarray, x0: np.ndarray, inv_span: np.ndarray, t: float, out: np.ndarray) -> None:
    for i in range(x.shape[0]):
        out[i] = linear_row(x, lin, x0, inv_span, i, t)


def catmull_rom(knots: list[list[float]] | np.ndarray, t: float) -> float:
    """One curve at one phase (convenience for tests and tools)."""
    return float(KnotTable([np.asarray(knots, float)]).catmull_rom(t)[0])


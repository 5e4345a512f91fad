"""Output arrays that a caller may hand in: a block's kernels write into the output port's own
vector on the hot path and into a fresh array when called on their own (tests, tools)."""

import numpy as np


def zeroed(out: np.ndarray | None, size: int) -> np.ndarray:
    """``out`` set to zero, or a new zero array of ``size`` when ``out`` is None."""
    if out is None:
        return np.zeros(size)
    out.fill(0.0)
    return out


def writable(out: np.ndarray | None, size: int) -> np.ndarray:
    """``out``, or a new uninitialised array of ``size`` when ``out`` is None (for kernels that
    write every entry)."""
    return np.empty(size) if out is None else out

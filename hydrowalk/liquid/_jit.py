"""``njit`` from numba when it is installed, else a no-op decorator.

The liquid kernels are written in the subset of Python that numba compiles. Without
numba they still run, as plain (slow) Python, so the block keeps working and the
tests still pass; install numba for the measured speed (docs/LIQUID.md).
"""

from collections.abc import Callable
from typing import Any

try:
    from numba import njit as _numba_njit

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised only on machines without numba
    _numba_njit = None
    HAVE_NUMBA = False


def njit(function: Callable[..., Any]) -> Callable[..., Any]:
    """Compile ``function`` with numba (cached on disk, no Python objects), if available."""
    if _numba_njit is None:
        return function
    return _numba_njit(cache=True, nogil=True, error_model="numpy")(function)


def njit_reassociating(function: Callable[..., Any]) -> Callable[..., Any]:
    """Like ``njit``, and lets the compiler reorder floating-point sums so loops vectorize.

    Only reassociation and fused multiply-add are allowed: NaN and infinity keep their meaning.
    The copy of such a function that numba links into a compiled caller is optimized again and
    rounds differently from the function's own compiled code; a caller runs the own code only if
    that is loaded first, so load it (call it once) before its callers run (docs/LIQUID.md).
    """
    if _numba_njit is None:
        return function
    return _numba_njit(cache=True, nogil=True, error_model="numpy", fastmath={"reassoc", "contract", "nsz"})(function)


def njit_inline(function: Callable[..., Any]) -> Callable[..., Any]:
    """A helper that numba inlines into each caller before compiling it, so the caller's options
    (``njit_reassociating``'s reordering, or none) govern the helper's arithmetic as well."""
    if _numba_njit is None:
        return function
    return _numba_njit(inline="always", nogil=True, error_model="numpy")(function)

"""``njit``: numba compilation (cached on disk) when numba is installed, else plain Python.

The implementation lives in ``hydrowalk.liquid._jit`` (where it was first needed); this
module is the shared import for the controller kernels.

numba's disk cache keys a kernel on its own source file: a kernel that calls an ``@njit``
helper from another module (e.g. ``hydrowalk.control.rotations``) is not recompiled when
only that helper's file changes. After editing such a helper, delete the stale
``__pycache__/*.nbi`` / ``*.nbc`` files of the calling modules.
"""

from hydrowalk.liquid._jit import HAVE_NUMBA, njit

__all__ = ["HAVE_NUMBA", "njit"]

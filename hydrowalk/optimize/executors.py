"""Where evaluations run: in-process, a process pool over all cores, or a Dask cluster.

All three are ``concurrent.futures.Executor``s mapping ``problems.evaluate`` over
(spec, vector) pairs; results do not depend on which one runs them.
"""

import concurrent.futures
from typing import Any

from hydrowalk.errors import ConfigError


class SerialExecutor(concurrent.futures.Executor):
    """Runs each call at submit time in this process (debugging, tests, one core)."""

    def submit(self, fn, /, *args: Any, **kwargs: Any) -> concurrent.futures.Future:
        future: concurrent.futures.Future = concurrent.futures.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as e:
            future.set_exception(e)
        return future


def make_executor(kind: str = "process", workers: int | None = None, dask_address: str | None = None) -> concurrent.futures.Executor:
    """``serial``, ``process`` (default: one worker per core) or ``dask`` (``dask_address`` = tcp://HOST:PORT)."""
    if dask_address:
        try:
            from distributed import Client
        except ImportError:
            raise ConfigError("--dask: the 'distributed' package is not installed; pip install 'hydrowalk[dask]'") from None
        client = Client(dask_address)
        executor = client.get_executor(pure=False)
        executor._hydrowalk_client = client  # keep the client alive with the executor
        return executor
    if kind == "serial":
        return SerialExecutor()
    if kind == "process":
        from hydrowalk.process_pool import process_pool

        return process_pool(workers)
    raise ConfigError(f"executor: unknown kind {kind!r}; allowed: serial, process, dask")

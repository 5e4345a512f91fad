"""Process pools whose workers end when the process that made them dies.

``concurrent.futures.ProcessPoolExecutor`` workers outlive a parent killed with SIGKILL (or
SIGTERM, which skips its shutdown): they keep running their queued simulations; five such
orphans of stopped optimizations and acceptance runs once held a 2-core machine's cores for
about 20 minutes. Every pool in hydrowalk comes from ``process_pool``:
each worker watches its parent and exits once it is gone.
"""

import concurrent.futures
import multiprocessing
import os
import threading
import time

PARENT_POLL_PERIOD = 0.5
"""How often a worker checks that its parent is alive [s]."""


def _exit_with_parent(parent_pid: int) -> None:
    def watch() -> None:
        while True:
            if os.getppid() != parent_pid:
                os._exit(3)
            time.sleep(PARENT_POLL_PERIOD)

    threading.Thread(target=watch, name="hydrowalk-parent-watch", daemon=True).start()


def process_pool(workers: int | None = None) -> concurrent.futures.ProcessPoolExecutor:
    """A pool of fresh interpreters (spawn: forking a process that holds Drake and Meshcat
    threads is unsafe), one per core by default, that exit with their parent."""
    return concurrent.futures.ProcessPoolExecutor(
        max_workers=workers or os.cpu_count() or 1,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=_exit_with_parent,
        initargs=(os.getpid(),),
    )

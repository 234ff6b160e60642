"""Local process pools that stop at once on Ctrl-C: workers ignore SIGINT, the parent cancels them.

A terminal's Ctrl-C goes to every process of the group. Left alone, each worker of a
:class:`~concurrent.futures.ProcessPoolExecutor` would print its own KeyboardInterrupt traceback,
and the parent's ``with`` block would wait for every queued task before the interrupt reached the
command. :func:`process_pool` has the workers ignore SIGINT (the parent alone decides) and, when
the block is left by an exception, cancels the queued tasks and terminates the workers.
"""

from __future__ import annotations

import signal
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager
from typing import Callable, Iterator


def _init(initializer: Callable | None, initargs: tuple) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)   # a forked worker inherits the command's handler
    if initializer is not None:
        initializer(*initargs)


def open_pool(max_workers: int, initializer: Callable | None = None, initargs: tuple = ()) -> ProcessPoolExecutor:
    """A pool whose workers ignore SIGINT; close it with :func:`close_pool`."""
    return ProcessPoolExecutor(max_workers=max_workers, initializer=_init, initargs=(initializer, initargs))


def close_pool(pool: ProcessPoolExecutor, failed: bool) -> None:
    """Wait for the workers, or (``failed``) cancel what is queued and terminate them."""
    if not failed:
        pool.shutdown(wait=True)
        return
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for p in processes:
        if p.is_alive():
            p.terminate()
    for p in processes:
        p.join(timeout=5)


@contextmanager
def process_pool(max_workers: int, initializer: Callable | None = None,
                 initargs: tuple = ()) -> Iterator[ProcessPoolExecutor]:
    """``with process_pool(n, init, args) as pool:`` — see the module docstring."""
    pool = open_pool(max_workers, initializer, initargs)
    try:
        yield pool
    except BaseException:
        close_pool(pool, failed=True)
        raise
    close_pool(pool, failed=False)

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

from .errors import AerosimError


def _init(initializer: Callable | None, initargs: tuple) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)   # a forked worker inherits the command's handler
    if initializer is not None:
        initializer(*initargs)


def open_pool(max_workers: int, initializer: Callable | None = None, initargs: tuple = (),
              fork: bool = False) -> ProcessPoolExecutor:
    """A pool whose workers ignore SIGINT; close it with :func:`close_pool`.

    ``fork=True`` starts the workers by forking: each inherits the parent's state as it is when
    the pool starts (a loaded JSBSim aircraft, a prepared problem), which nothing needs to pickle.
    """
    import multiprocessing

    ctx = multiprocessing.get_context("fork") if fork else None
    return ProcessPoolExecutor(max_workers=max_workers, initializer=_init, initargs=(initializer, initargs),
                               mp_context=ctx)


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
                 initargs: tuple = (), fork: bool = False) -> Iterator[ProcessPoolExecutor]:
    """``with process_pool(n, init, args) as pool:`` — see the module docstring."""
    pool = open_pool(max_workers, initializer, initargs, fork)
    try:
        yield pool
    except BaseException:
        close_pool(pool, failed=True)
        raise
    close_pool(pool, failed=False)


def _forked(fn: Callable, item, conn) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:
        conn.send((True, fn(item)))
    except BaseException as exc:  # sent to the parent, which raises it
        try:
            conn.send((False, exc))
        except Exception:
            conn.send((False, RuntimeError(f"{type(exc).__name__}: {exc}")))
    finally:
        conn.close()


def fork_map(fn: Callable, items: list, workers: int) -> Iterator[tuple[int, object]]:
    """``(index, fn(item))`` for every item as it finishes, each in a process forked for it alone.

    Every call starts from this process's state as it is now (a loaded JSBSim aircraft keeps
    bits of its history from run to run): the results do not depend on the order the items run
    in, nor on ``workers``, the number run at once. A child's exception is raised here; on any
    exception or interrupt the running children are terminated. In a daemonic process (a Dask or
    pool worker), which may not have children, the items run here one after the other: ``fn``
    must then leave nothing behind that the next item would see (the diagnosis's candidates
    reload their aircraft).
    """
    import multiprocessing
    from multiprocessing.connection import wait

    if multiprocessing.current_process().daemon:
        for i, item in enumerate(items):
            yield i, fn(item)
        return

    ctx = multiprocessing.get_context("fork")
    pending = list(enumerate(items))
    running: dict = {}       # connection -> (index, process)
    try:
        while pending or running:
            while pending and len(running) < max(int(workers), 1):
                i, item = pending.pop(0)
                recv, send = ctx.Pipe(duplex=False)
                p = ctx.Process(target=_forked, args=(fn, item, send), daemon=True)
                p.start()
                send.close()
                running[recv] = (i, p)
            for conn in wait(list(running)):
                i, p = running.pop(conn)
                try:
                    ok, value = conn.recv()
                except EOFError:
                    ok, value = False, RuntimeError(f"worker for item {i} died (exit code {p.exitcode})")
                conn.close()
                p.join()
                if not ok:
                    raise value
                yield i, value
    finally:
        for conn, (_, p) in running.items():
            if p.is_alive():
                p.terminate()
            p.join(timeout=5)
            conn.close()


@contextmanager
def dask_client(scheduler):
    """``with dask_client(address_or_client) as client:`` — a ``distributed.Client`` for a
    scheduler address (closed on leaving), or the given Client (left open)."""
    try:
        from distributed import Client
    except ImportError:
        raise AerosimError("--scheduler needs Dask: pip install 'aerosim-sysid[dask]'") from None
    own = not isinstance(scheduler, Client)
    client = Client(scheduler) if own else scheduler
    try:
        yield client
    finally:
        if own:
            client.close()

"""Where a batch's jobs run: in this process, a local process pool, or a Ray cluster.

Each backend takes the jobs and yields one record per job as it finishes (in any order).
Stopping the iteration early (Ctrl-C, an error in the caller) ends the workers: nothing
keeps running in the background.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import sys
from collections.abc import Iterator, Sequence
from functools import partial

from mirosot_sim.batch.jobs import execute

BACKENDS = ("local", "ray")


def default_workers() -> int:
    """Every core this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def warm_up(league: str = "middle") -> None:
    """Compile (or load from numba's on-disk cache) the planner and physics kernels in
    this process before any worker starts: forked workers inherit them, spawned and Ray
    workers load the cache this fills, so no worker compiles on its own."""
    from mirosot_sim.physics import World
    from planners.warmup import warm_up as warm_planners

    warm_planners()
    World.from_config(league, blue=1, yellow=1)  # builds the physics kernels


def _quiet_worker() -> None:
    # Ctrl-C reaches the whole process group: the parent alone handles it (keeps what
    # finished and ends the pool), so workers ignore it instead of dying with tracebacks
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def run_local(jobs: Sequence, workers: int) -> Iterator:
    """One worker: in this process, in order. More: a pool of forked processes (spawned
    where fork is missing), one job at a time each, so the slow ones balance out."""
    if workers <= 1:
        for job in jobs:
            yield execute(job, 1, "local")
        return
    method = (
        "fork" if "fork" in mp.get_all_start_methods() and sys.platform != "darwin" else "spawn"
    )
    ctx = mp.get_context(method)
    pool = ctx.Pool(workers, initializer=_quiet_worker)
    try:
        yield from pool.imap_unordered(partial(execute, workers=workers, backend="local"), jobs)
        pool.close()
    finally:
        pool.terminate()
        pool.join()


def _execute_remote(job, workers: int):
    return execute(job, workers, "ray")


def run_ray(jobs: Sequence, workers: int, address: str | None = None) -> Iterator:
    """On Ray: the cluster at ``address`` (``ray start --head`` prints it; ``auto``: the
    one this machine belongs to), else a local instance of ``workers`` CPUs on the loopback
    interface, shut down at the end. At most ``workers`` jobs run at once."""
    try:
        import ray
    except ImportError:
        raise ValueError("--backend ray needs Ray: pip install 'mirosot-sim[ray]'") from None
    started = not ray.is_initialized()
    if started:
        if address:
            ray.init(address=address, include_dashboard=False, log_to_driver=False)
        else:
            ray.init(
                num_cpus=workers,
                include_dashboard=False,
                log_to_driver=False,
                _node_ip_address="127.0.0.1",
            )
    remote = ray.remote(num_cpus=1, max_retries=0)(_execute_remote)
    pending: list = []
    todo = list(jobs)
    try:
        while todo or pending:
            while todo and len(pending) < 2 * workers:  # one queued behind each running
                pending.append(remote.remote(todo.pop(0), workers))
            ready, pending = ray.wait(pending, num_returns=1)
            yield ray.get(ready[0])
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)
        if started:
            ray.shutdown()


def run(jobs: Sequence, backend: str, workers: int, address: str | None = None) -> Iterator:
    """The backend's records for ``jobs``."""
    if backend == "local":
        return run_local(jobs, workers)
    if backend == "ray":
        return run_ray(jobs, workers, address)
    raise ValueError(f"unknown backend {backend!r}; valid backends: {', '.join(BACKENDS)}")

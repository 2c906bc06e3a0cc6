"""Where benchmark trials run: ``local``, a process pool on this machine (the default), or
``dask``, a Dask distributed cluster - an existing one at ``--scheduler ADDRESS``, else a
LocalCluster of ``--dask-workers`` processes started for the run.

Every trial is a function of its task alone (a TrialSpec or a job tuple: scenario, seeds,
planner, robot, config overrides): nothing reaches a worker through a global, so where a
task runs does not change its result, and results come back in task order whichever
finishes first. Dask is imported only with ``--backend dask``; nothing else needs it.
"""

from __future__ import annotations

import argparse
import hashlib
import logging
import multiprocessing
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Sequence

BACKENDS = ("local", "dask")


class BackendError(RuntimeError):
    """The backend cannot run the tasks (Dask missing, scheduler unreachable, workers that
    run another dynamic_gap); the message says which and what to do."""


@dataclass(frozen=True)
class Backend:
    name: str = "local"
    workers: int = 1                 # local: processes
    scheduler: str | None = None     # dask: address of a running scheduler (None: a LocalCluster)
    dask_workers: int | None = None  # dask LocalCluster: worker processes (None: `workers`)

    def describe(self) -> dict:
        """The backend as recorded in a benchmark's JSON protocol."""
        if self.name == "local":
            return {"backend": "local", "workers": self.workers}
        return {"backend": "dask", "scheduler": self.scheduler,
                "dask_workers": None if self.scheduler else self.dask_workers or self.workers}


def add_arguments(p: argparse.ArgumentParser) -> None:
    """``--backend``, ``--scheduler``, ``--dask-workers`` (``--workers`` is the benchmark's)."""
    p.add_argument("--backend", choices=BACKENDS, default="local",
                   help="local: a process pool of --workers on this machine; dask: a Dask cluster "
                        "(--scheduler, or a LocalCluster of --dask-workers); results are the same")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="with --backend dask: a running scheduler, e.g. tcp://10.0.0.5:8786")
    p.add_argument("--dask-workers", type=int, default=None, metavar="N",
                   help="with --backend dask and no --scheduler: LocalCluster processes (default --workers)")


def from_args(args: argparse.Namespace) -> Backend:
    return Backend(args.backend, args.workers, args.scheduler, args.dask_workers)


def validate(args: argparse.Namespace) -> str | None:
    """The error line for inconsistent backend options, or None."""
    if args.backend != "dask" and (args.scheduler is not None or args.dask_workers is not None):
        given = "--scheduler" if args.scheduler is not None else "--dask-workers"
        return f"{given} needs --backend dask (got --backend {args.backend})"
    if args.scheduler is not None and args.dask_workers is not None:
        return f"--dask-workers sizes a LocalCluster; the cluster at --scheduler {args.scheduler} has its own workers"
    if args.dask_workers is not None and args.dask_workers < 1:
        return f"--dask-workers must be >= 1 (got {args.dask_workers})"
    if args.scheduler is not None and not args.scheduler.strip():
        return f"--scheduler must be an address such as tcp://host:8786 (got {args.scheduler!r})"
    return None


def map_ordered(fn: Callable[[Any], Any], items: Sequence, backend: Backend,
                on_done: Callable[[], None] | None = None) -> list:
    """``[fn(x) for x in items]`` on the backend; `fn` must be a module-level function and the
    items picklable; ``on_done()`` is called as each task finishes (progress)."""
    done = on_done or (lambda: None)
    if backend.name == "dask":
        return _map_dask(fn, list(items), backend, done)
    if backend.name != "local":
        raise ValueError(f"backend must be one of {', '.join(BACKENDS)} (got {backend.name!r})")
    return _map_local(fn, list(items), backend.workers, done)


class _Indexed:
    """fn(item) with the item's index, so unordered completions can be put back in order."""

    def __init__(self, fn):
        self.fn = fn

    def __call__(self, indexed):
        i, item = indexed
        return i, self.fn(item)


def _map_local(fn, items: list, workers: int, done) -> list:
    if workers <= 1 or len(items) <= 1:
        results = []
        for item in items:
            results.append(fn(item))
            done()
        return results
    # fork: workers inherit what the parent loaded (scenarios, planned global paths)
    methods = multiprocessing.get_all_start_methods()
    ctx = multiprocessing.get_context("fork" if "fork" in methods else None)
    out: dict[int, Any] = {}
    with ctx.Pool(min(workers, len(items))) as pool:
        for i, result in pool.imap_unordered(_Indexed(fn), list(enumerate(items))):
            out[i] = result
            done()
    return [out[i] for i in range(len(items))]


def _import_distributed():
    try:
        import distributed
    except ImportError as e:
        raise BackendError("--backend dask needs Dask distributed, which is not installed "
                           f"({e}); Debian: apt-get install python3-distributed, pip: "
                           "pip install 'dynamic-gap[dask]'") from None
    return distributed


def _map_dask(fn, items: list, backend: Backend, done) -> list:
    distributed = _import_distributed()
    cluster = None
    try:
        if backend.scheduler:
            try:
                client = distributed.Client(backend.scheduler, timeout="30s")
            except (OSError, TimeoutError) as e:
                raise BackendError(f"--scheduler {backend.scheduler}: no Dask scheduler reachable ({e})") from None
        else:
            # one thread per process: a trial holds the GIL for most of its time
            cluster = distributed.LocalCluster(n_workers=backend.dask_workers or backend.workers,
                                               threads_per_worker=1, processes=True,
                                               dashboard_address=None, silence_logs=logging.ERROR)
            client = distributed.Client(cluster)
        with client:
            check_workers(client)
            # pure=False: every item is its own task, even two equal ones
            futures = client.map(fn, items, pure=False)
            index = {f.key: i for i, f in enumerate(futures)}
            out: list = [None] * len(items)
            for future in distributed.as_completed(futures):
                out[index[future.key]] = future.result()
                done()
            return out
    finally:
        if cluster is not None:
            cluster.close()


def fingerprint() -> dict:
    """What a worker must share with the client for identical results: the package version,
    a digest of its Python sources and scenario files, and a digest of the compiled core."""
    import dynamic_gap
    from dynamic_gap import _core

    # Every directory of the package, in any order (a catkin devel space splits it: core in
    # devel/, sources in the checkout, and a spawned worker lists the two the other way round).
    entries = []
    for root in sorted({Path(p).resolve() for p in dynamic_gap.__path__}):
        for f in root.rglob("*"):
            if f.is_file() and f.suffix not in (".pyc", ".so"):
                entries.append((str(f.relative_to(root)), hashlib.sha256(f.read_bytes()).hexdigest()))
    core = Path(_core.__file__).resolve()
    sources = hashlib.sha256()
    for name, digest in sorted(entries):
        sources.update(name.encode() + b"\0" + digest.encode())
    # The --params file in force (named by an environment variable of this machine only).
    from dynamic_gap.parameter_overrides import ENV, core_values

    path = os.environ.get(ENV)
    params = repr(sorted(core_values(path).items())) if path else "none"
    return {"version": dynamic_gap.__version__, "params": hashlib.sha256(params.encode()).hexdigest()[:16], "sources": sources.hexdigest()[:16],
            "core": hashlib.sha256(core.read_bytes()).hexdigest()[:16]}


def check_workers(client) -> None:
    """Refuses workers whose dynamic_gap differs from this one in version or sources (their
    trials would not be the ones asked for); warns about another build of the core (compiler
    or flags can change the last bits of floating point, and so outcomes)."""
    mine = fingerprint()
    theirs = client.run(fingerprint, on_error="return")
    if not theirs:
        raise BackendError("the Dask cluster has no workers (start some with `dask worker ADDRESS`)")
    for worker, fp in sorted(theirs.items()):
        if isinstance(fp, BaseException):  # e.g. an older dynamic_gap without this module
            raise BackendError(f"worker {worker} cannot run this dynamic_gap ({type(fp).__name__}: {fp}): "
                               "install the same dynamic_gap on every machine")
        if fp.get("params") != mine["params"]:
            from dynamic_gap.parameter_overrides import ENV

            raise BackendError(f"worker {worker} does not apply this run's --params values (the file is named by "
                               f"{ENV} on this machine only): start the workers with the same {ENV}, or sweep "
                               "the values with bench sweep PARAM=value")
        for key in ("version", "sources"):
            if fp[key] != mine[key]:
                raise BackendError(f"worker {worker} runs dynamic_gap {key} {fp[key]}, this machine {mine[key]}: "
                                   "install the same dynamic_gap on every machine")
        if fp["core"] != mine["core"]:
            print(f"warning: worker {worker} runs another build of dynamic_gap._core ({fp['core']}, here "
                  f"{mine['core']}): results can differ from a local run; install one build everywhere",
                  file=sys.stderr)

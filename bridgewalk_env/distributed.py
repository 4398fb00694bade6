"""Ray, the one optional engine for embarrassingly parallel work (``pip install ".[ray]"``).

Training seeds (``train.py --seeds … --ray``), evaluation jobs (``evaluate.py --ray``) and
the differential-evolution populations (``bridgewalk gait optimize|tune --ray``) run on
Ray through this module; without ``--ray`` they run locally as before. Three pieces:

- :func:`ray_session` — a context manager: a local Ray (``address`` None or ``"local"``),
  or a connection to a running cluster (``"auto"``: the one ``ray start --head`` started
  on this machine; ``HOST:PORT`` or ``ray://HOST:PORT``: that head node). An address that
  does not answer is refused with :class:`RayUnreachable` before any work starts (Ray
  itself would retry for minutes). A session that is already open (an outer
  ``ray_session``, a test's ``ray.init``) is reused and left open.
- :func:`ray_map` — a picklable function over argument tuples, one Ray task each; the
  results come back in task order, so a caller gets what its local loop gives.
- :func:`ray_pool` — Ray's ``multiprocessing.Pool``; its ``map`` is the ``workers``
  argument of ``scipy.optimize.differential_evolution``.

Ray is imported only inside these functions: the package imports and runs without it.
On a cluster every node needs the project installed (``pip install ".[ray]"``) and the
files a task reads or writes (models, ``--log-dir``) at the same path: a shared folder.
"""

from __future__ import annotations

import os
import socket
from contextlib import contextmanager
from typing import Any, Callable, Iterator, Sequence

__all__ = ["RayNotInstalled", "RayUnreachable", "RayStartFailed", "RAY_ERRORS", "import_ray", "check_reachable",
           "ray_session", "ray_map", "ray_pool", "add_ray_option", "LOCAL", "AUTO"]

LOCAL = "local"
"""``--ray`` with no address: start a Ray on this machine."""
AUTO = "auto"
"""``--ray auto``: the cluster started on this machine by ``ray start --head``."""
INSTALL_HINT = 'pip install ".[ray]"'
CONNECT_TIMEOUT_S = 5.0
"""How long a head node's port may take to accept a connection before it counts as unreachable."""


class RayNotInstalled(ImportError):
    """``--ray`` was asked for, but Ray (the optional extra) is not installed."""


class RayUnreachable(ConnectionError):
    """No Ray cluster answers at the given address (nothing was started)."""


class RayStartFailed(RuntimeError):
    """A local Ray did not come up (nothing was run)."""


RAY_ERRORS = (RayNotInstalled, RayUnreachable, RayStartFailed)
"""What a command line reports as an error of its ``--ray`` option."""


def add_ray_option(parser, what: str) -> None:
    """Add ``--ray [ADDRESS]`` to an ``argparse`` parser (None when not given, ``"local"``
    when given bare); ``what`` says what runs on Ray (its help's first words)."""
    parser.add_argument("--ray", nargs="?", const=LOCAL, metavar="ADDRESS",
                        help=f"{what}; ADDRESS: none or {LOCAL!r} a Ray on this machine, {AUTO!r} the cluster "
                             f"started here by `ray start --head`, HOST:PORT a head node (needs {INSTALL_HINT})")


def import_ray():
    """The ``ray`` module, or :class:`RayNotInstalled` saying how to install it."""
    try:
        import ray
    except ImportError as exc:
        raise RayNotInstalled(f"--ray needs Ray, an optional extra: {INSTALL_HINT} (or pip install \"ray>=2.9\"); "
                              f"without --ray everything runs locally ({exc})") from None
    return ray


def _host_port(address: str) -> tuple[str, int]:
    """``HOST:PORT`` (or ``ray://HOST:PORT``) split, or ValueError naming the forms allowed."""
    bare = address[len("ray://"):] if address.startswith("ray://") else address
    host, sep, port = bare.rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ValueError(f"--ray address must be {LOCAL!r}, {AUTO!r}, HOST:PORT or ray://HOST:PORT (e.g. "
                         f"10.0.0.5:6379), got {address!r}")
    return host.strip("[]"), int(port)


def _resolve_auto() -> str:
    """The address ``--ray auto`` means (RAY_ADDRESS, else the cluster ``ray start`` recorded here)."""
    try:
        from ray._private.services import canonicalize_bootstrap_address
    except ImportError:  # a Ray without this helper: let ray.init find it
        return AUTO
    try:
        resolved = canonicalize_bootstrap_address(AUTO)
    except ConnectionError as exc:
        raise RayUnreachable(f"--ray {AUTO}: no running Ray cluster found on this machine ({exc}); start one with "
                             "`ray start --head`, or give its address, HOST:PORT") from None
    return resolved or AUTO


def check_reachable(address: str, timeout: float = CONNECT_TIMEOUT_S) -> str:
    """Refuse an address where no Ray head node answers, before Ray is asked (it would
    retry for minutes); returns the address to connect to.

    Parameters
    ----------
    address : str
        ``"auto"``, ``HOST:PORT`` or ``ray://HOST:PORT``.
    timeout : float
        Seconds the head node's port may take to accept a TCP connection.

    Raises
    ------
    ValueError
        ``address`` is none of those forms.
    RayUnreachable
        Nothing accepts a connection there.
    """
    target = _resolve_auto() if address == AUTO else address
    if target == AUTO:
        return target
    host, port = _host_port(target)
    try:
        with socket.create_connection((host, port), timeout=timeout):
            pass
    except OSError as exc:
        shown = address if target == address else f"{address} ({target})"
        raise RayUnreachable(f"--ray {shown}: no Ray cluster answers at {host}:{port} within {timeout:g} s "
                             f"({type(exc).__name__}: {exc}); start its head node with `ray start --head`, or "
                             f"check the address; nothing was started") from None
    return target


@contextmanager
def ray_session(address: str | None = None, num_cpus: int | None = None) -> Iterator[Any]:
    """An open Ray session for the ``with`` block; yields the ``ray`` module.

    Parameters
    ----------
    address : str or None
        None or ``"local"``: start a Ray on this machine (shut down at the end of the block);
        ``"auto"``: the cluster started here by ``ray start --head``; ``HOST:PORT`` or
        ``ray://HOST:PORT``: that cluster's head node (disconnected at the end, the cluster
        keeps running).
    num_cpus : int, optional
        CPUs of a local Ray (default: this machine's); ignored for a cluster.

    Raises
    ------
    RayNotInstalled
        Ray is not installed.
    ValueError
        A malformed address or ``num_cpus``.
    RayUnreachable
        No cluster answers at ``address``; raised before anything is started.
    RayStartFailed
        A local Ray did not come up.

    Notes
    -----
    Where Ray is already initialised in this process that session is reused and left open
    at the end (a cluster address is still checked: it must answer).
    """
    if address is not None and not isinstance(address, str):
        raise ValueError(f"address must be None, {LOCAL!r}, {AUTO!r} or HOST:PORT, got {address!r}")
    if num_cpus is not None and (isinstance(num_cpus, bool) or int(num_cpus) != num_cpus or num_cpus < 1):
        raise ValueError(f"num_cpus must be a positive integer or None, got {num_cpus!r}")
    local = address in (None, LOCAL)
    if not local and address != AUTO:
        _host_port(address)  # a malformed address is refused even before Ray is imported
    ray = import_ray()
    target = None if local else check_reachable(address)
    if ray.is_initialized():
        yield ray
        return
    if local:
        _start_local(ray, int(num_cpus or os.cpu_count() or 1))
    else:
        try:
            ray.init(address=target)
        except ConnectionError as exc:
            raise RayUnreachable(f"--ray {address}: could not connect to the Ray cluster ({exc}); nothing was "
                                 "started") from None
    try:
        yield ray
    finally:
        ray.shutdown()


def _start_local(ray, num_cpus: int) -> None:
    """``ray.init`` of a local Ray; a node that does not come up is :class:`RayStartFailed`.

    On a machine whose cores are all busy, Ray's helper processes can miss the raylet's
    fixed start-up window ("The current node timed out during startup"). It is not tried
    again: the processes a failed start leaves behind live until this process ends, and a
    second start beside them finds the machine busier still.
    """
    try:
        ray.init(address=LOCAL, num_cpus=num_cpus, include_dashboard=False)
    except Exception as exc:  # Ray raises a bare Exception for this
        if "timed out during startup" not in str(exc):
            raise
        raise RayStartFailed(f"--ray: a local Ray did not start ({exc}); the machine may be overloaded: see "
                             "/tmp/ray/session_latest/logs/raylet.out, try again later, or run without --ray") from None


def _require_session():
    ray = import_ray()
    if not ray.is_initialized():
        raise RuntimeError("no Ray session is open: call this inside `with ray_session(address):`")
    return ray


def ray_map(function: Callable[..., Any], tasks: Sequence[tuple], num_cpus: float = 1,
            done: Callable[[int, Any], None] | None = None) -> list[Any]:
    """``[function(*task) for task in tasks]``, one Ray task per element, results in task order.

    Parameters
    ----------
    function : callable
        A module-level (picklable) function; its arguments and result must pickle too.
    tasks : sequence of tuple
        The arguments of each call.
    num_cpus : float
        CPUs Ray reserves for each task (default 1).
    done : callable, optional
        ``done(index, result)`` as each task finishes, in the order they finish (progress).

    Returns
    -------
    list
        The results, ``results[i]`` that of ``tasks[i]``.

    Raises
    ------
    RuntimeError
        No Ray session is open (:func:`ray_session`).
    Exception
        The first task's exception (Ray re-raises it as an instance of its own class); the
        tasks still queued are cancelled. A task is never retried: its side effects (a run
        directory) would meet a second attempt.
    """
    ray = _require_session()
    if num_cpus <= 0:
        raise ValueError(f"num_cpus must be > 0, got {num_cpus!r}")
    remote = ray.remote(num_cpus=num_cpus, max_retries=0)(function)
    refs = [remote.remote(*task) for task in tasks]
    index = {ref: i for i, ref in enumerate(refs)}
    results: list[Any] = [None] * len(refs)
    pending = list(refs)
    try:
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            for ref in ready:
                i = index[ref]
                results[i] = ray.get(ref)
                if done is not None:
                    done(i, results[i])
    except BaseException:
        for ref in pending:
            ray.cancel(ref, force=True)
        raise
    return results


@contextmanager
def ray_pool(processes: int | None = None) -> Iterator[Any]:
    """Ray's ``multiprocessing.Pool`` in the open session, closed at the end of the block.

    Parameters
    ----------
    processes : int, optional
        Pool processes (Ray actors); default one per CPU of the cluster.

    Yields
    ------
    ray.util.multiprocessing.Pool
        Its ``map`` is a drop-in ``workers`` for ``scipy.optimize.differential_evolution``
        (results in input order).
    """
    _require_session()
    if processes is not None and (isinstance(processes, bool) or int(processes) != processes or processes < 1):
        raise ValueError(f"processes must be a positive integer or None, got {processes!r}")
    from ray.util.multiprocessing import Pool

    pool = Pool(processes=processes)
    try:
        yield pool
    finally:
        pool.terminate()

"""Sweeps: one card run by DATCOM at every point of a grid of input values, gathered into one dataset.

:func:`run_sweep` takes a card and the variables to vary (:mod:`datcomkit.sweep_spec`: the grammar,
which case, array elements, flight conditions), makes each point's card (the typed card with the
values set, written by :func:`~datcomkit.card.write_card`), runs DATCOM on it, reads the output and
returns the dataset of :mod:`datcomkit.sweep_data` (the schema of ``output.to_xarray()`` with the
swept variables as leading dimensions, each point's status and message, Cma, the static margin and
the neutral point).

Execution: points are sent in jobs of about :data:`CHUNK` (:func:`job_ends`) to one top-level worker function
(:func:`run_job`: the job's runs, then their outputs read and flattened to tidy records, all in the
worker; the parent only assembles); ``executor`` is any :class:`concurrent.futures.Executor` (a Dask
cluster's through ``client.get_executor()``); without one, ``jobs`` > 1 makes a process pool and ``jobs`` = 1 runs in
this process.  Each worker finds DATCOM by :func:`~datcomkit.runner.find_executable`'s rules (the
path given, else ``$DATCOMKIT_DATCOM``, else ``datcom`` on its PATH) and checks that it is the program
the sweep's cache is keyed with (the same SHA-256, taken where the sweep starts: here, or on one
worker of an executor given), else the sweep stops with a :class:`~datcomkit.errors.RunError` naming
the worker's host.

Cache: with ``cache`` (a folder), each finished point is a file ``<sha256>.point`` named by the SHA-256
of the executable's digest and the point's card text, written whole (a temporary file renamed over it)
as soon as the point is read: by whoever reads it when that is on this machine (this process, or the
sweep's own pool's workers), else (an executor's workers, which may run elsewhere: they send the outputs
back) by this process as their job returns. An interrupted sweep keeps its finished points, and a rerun
runs only the points whose card (or executable) changed. A point that timed out is run again when the
new timeout is longer than its own; one killed from outside (SIGINT, SIGTERM, SIGHUP) is not kept. An
entry holds the card, DATCOM's status, message and printed output, which a rerun reads again (and
classifies as a fresh run would): a better reader needs no new runs. Its first line is a JSON object
(the card, the status and the rest, and the length in bytes of the output, null when DATCOM printed
none); the output follows as DATCOM printed it, byte for byte (JSON-escaping it took as long as writing
the file). The cache is the only file written here.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import os
import signal
import socket
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import Executor, Future, ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .atomic import write_whole
from .errors import RunError
from .output.memo import PageMemo
from .runner import DEFAULT_TIMEOUT, Executable, RunResult, classified, find_executable, run_unread
from .sweep_data import ALPHA_REF, STATUSES, Cells, assemble
from .sweep_spec import Vary, card_at, from_api, note, parse, resolve

if TYPE_CHECKING:
    import xarray

    from .card import Card
    from .output import DatcomOutput
    from .units import LengthUnit

# Points per job, in a pool and in this process alike: a process pool costs ~0.3 ms per job and Dask ~1-2 ms,
# against ~10 ms of work per point (DATCOM's run and reading its output); a job runs its points first and reads
# them after (run_job), and the more readings in a row the faster each; the progress follows each job.  Freya's
# 100 points, in turns (2026-12-22): at --jobs 1 datcomkit's own CPU per point 4.3 ms in jobs of 8, 4.1 in 16,
# 4.0 in 32 (9 turns); at --jobs 2, 6.2 ms a point in 16 against 6.6-6.8 in 4 to 12 (7 turns, a noisy stretch).
CHUNK = 16
NOT_KEPT = {-signal.SIGINT, -signal.SIGTERM, -signal.SIGHUP}  # a run stopped from outside is run again
CACHE_FORMAT = "datcomkit sweep point"
CACHE_VERSION = 2  # 1: the output inside the JSON (a .json file), read no more: its points run again


@dataclass(frozen=True)
class Task:
    """One point's work: its ``index`` (row-major over the grid) and card text, and the ``cached`` result to
    read again instead of running (None: run it)."""

    index: int
    card_text: str
    cached: RunResult | None


@dataclass(frozen=True)
class Job:
    """A chunk of tasks for one worker call, with how to find DATCOM there: ``datcom`` (the path given, or
    None: the worker's own ``$DATCOMKIT_DATCOM`` or PATH), ``style``, and the ``digest`` it must have."""

    tasks: tuple[Task, ...]
    datcom: str | None
    style: str | None
    digest: str
    timeout: float
    keep_output: bool  # return the printed output (for the parent's cache)
    origin: tuple[str, int]  # the host and process the sweep runs in: a worker elsewhere names its host
    cache: str | None  # the cache folder the worker writes its points' entries to (None: none, or the parent does)


@dataclass(frozen=True)
class PointResult:
    """What a worker returns for one point: its ``index``, DATCOM's result (``output_text`` only when the
    job asked for it), the cells read from its output (None: no output read) and per configuration the
    moment reference and reference length DATCOM printed (for cards that give none)."""

    index: int
    result: RunResult
    cells: Cells | None
    printed: dict[tuple[int, str], tuple[float, float]]
    fresh: bool


@dataclass
class SweepResult:
    """A sweep's dataset and what it took: points per status, how many ran and how many came from the
    cache, the wall time in seconds and the notes on the specs (flight conditions)."""

    dataset: xarray.Dataset
    statuses: dict[str, int]
    ran: int
    cached: int
    seconds: float
    notes: tuple[str, ...] = ()
    varies: tuple[Vary, ...] = field(default=())

    def lines(self) -> list[str]:
        """The summary the command line prints."""
        done = ", ".join(f"{count} {status.replace('_', ' ')}" for status, count in self.statuses.items() if count)
        total = sum(self.statuses.values())
        out = [f"{total} points ({done}): {self.ran} run, {self.cached} from the cache, {self.seconds:.2f} s"]
        for vary in self.varies:  # where each spec was set: the default rule's choice said, not left silent
            which = ("the case named" if vary.case is not None else
                     f"the case(s) whose own cards give ${vary.namelist}; SAVE carries it on")
            out.append(f"{vary.target}: {len(vary.values)} values {min(vary.values):g} to {max(vary.values):g}, set "
                       f"in case {', '.join(map(str, vary.cases))} ({which})")
        out += list(self.notes)
        # each kind of failure: how many, and the first one's point and message
        if "status" in self.dataset and "message" in self.dataset:
            codes = self.dataset["status"].values.ravel()
            messages = self.dataset["message"].values.ravel()
            for code, status in enumerate(STATUSES):
                where = np.flatnonzero(codes == code)
                if status != "ok" and where.size:
                    point = np.unravel_index(where[0], self.dataset["status"].shape)
                    at = ", ".join(f"{dim} {self.dataset[dim].values[i]:g}"
                                   for dim, i in zip(self.dataset["status"].dims, point))
                    out.append(f"{status.replace('_', ' ')}: {where.size} point(s), the first at {at}: "
                               f"{messages[where[0]]}")
        if "x_np" in self.dataset:
            x_np = self.dataset["x_np"].values
            finite = x_np[np.isfinite(x_np)]
            if finite.size:
                out.append(f"neutral point x_np {finite.min():.5g} to {finite.max():.5g} "
                           f"{self.dataset['x_np'].attrs.get('units', '')} (at alpha "
                           f"{self.dataset['x_np'].attrs['alpha_ref']:g} deg), static margin "
                           f"{np.nanmin(self.dataset['static_margin'].values):.4g} to "
                           f"{np.nanmax(self.dataset['static_margin'].values):.4g} of the reference chord")
        return out


def run_sweep(card: Card | str | os.PathLike, vary: Mapping[str, str | Sequence[float]] | Sequence[str | Vary], *,
              datcom: str | os.PathLike | None = None, style: str | None = None, executor: Executor | None = None,
              jobs: int = 1, cache: str | os.PathLike | None = None, timeout: float = DEFAULT_TIMEOUT,
              alpha_ref: float = ALPHA_REF,
              progress: Callable[[int, int, int], None] | None = None) -> SweepResult:
    """Run the sweep (module docstring) and gather it.

    ``card`` a :class:`~datcomkit.card.Card` or a card's path; ``vary`` ``{"SYNTHS.XCG": "0.15:0.2:11",
    "WGPLNF.TWISTA": [-2, -1, 0]}`` or ``["SYNTHS.XCG=0.15:0.2:11", ...]`` (the grid is their cartesian
    product, the first spec the slowest-varying); ``datcom`` and ``style`` as
    :func:`~datcomkit.runner.find_executable` takes them; ``executor`` any Executor (or a Dask
    ``Client``: its ``get_executor()``), else a process pool of ``jobs`` (1: this process, no pool — a
    library call starts no processes unasked); ``cache`` a folder of finished points (None: none);
    ``timeout`` per run in seconds; ``alpha_ref`` in degrees; ``progress(done, total, cached)`` once before
    the first run (done 0) and after each task, ``cached`` the points the cache gave.
    """
    from .card import Card, read_card

    started = time.perf_counter()
    if not isinstance(card, Card):
        card = read_card(card)
    varies = resolve(_varies(vary), card)
    points = list(itertools.product(*(v.values for v in varies)))
    if hasattr(executor, "get_executor"):  # a dask.distributed.Client
        executor = executor.get_executor()
    datcom = None if datcom is None else os.fspath(datcom)
    own = executor is None and jobs > 1 and len(points) > 1
    pool = ProcessPoolExecutor(max_workers=jobs, initializer=_ignore_interrupts) if own else executor
    origin = (socket.gethostname(), os.getpid())
    try:
        found = probe(datcom, style, origin) if pool is None or own else pool.submit(probe, datcom, style,
                                                                                    origin).result()
        # The cache is written where the points are read when that is this machine (here, or our own pool's
        # workers: no output sent back, no parent's time spent); an executor's workers may be elsewhere
        local = None if cache is None or (pool is not None and not own) else os.fspath(cache)
        job = Job((), datcom, style, found[1].digest, timeout, cache is not None and local is None, origin, local)
        futures: list[Future] = []  # the pool starts on the first points while the later ones' cards are written
        submit = None if pool is None else lambda chunk: futures.append(pool.submit(run_job, replace(job, tasks=chunk)))
        ends = job_ends(len(points), jobs if own else 1 if pool is None else None)
        try:
            tasks, references, cached = _tasks(card, varies, points, found[1].digest, cache, timeout, ends, submit)
        except BaseException:
            _cancel(futures)
            raise
        if progress is not None:
            progress(0, len(tasks), cached)
        results = _gather(pool, futures, tasks, ends, job, cache, None if progress is None else
                          lambda done: progress(done, len(tasks), cached))
        if own:
            pool.shutdown(wait=False)  # the workers stop while the dataset is made (joined below: none outlives this)
        dataset = assemble(card, varies, results, references, alpha_ref=alpha_ref, digest=found[1].digest)
    finally:
        if own:
            pool.shutdown(wait=True, cancel_futures=True)
    statuses = {status: sum(r.result.status == status for r in results) for status in STATUSES}
    notes = tuple(n for n in (note(v) for v in varies) if n)
    return SweepResult(dataset, statuses, len(points) - cached, cached, time.perf_counter() - started, notes, varies)


def _varies(vary) -> list[Vary]:
    if isinstance(vary, Mapping):
        return [from_api(key, values) for key, values in vary.items()]
    if isinstance(vary, str):
        raise TypeError("vary: a mapping {'NAMELIST.VAR': values} or a list of 'NAMELIST.VAR=...' specs")
    return [v if isinstance(v, Vary) else parse(v) for v in vary]


def _ignore_interrupts() -> None:
    """A pool worker's start: Ctrl-C is the parent's to handle (DATCOM runs in a process group of its own)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


_FOUND: dict[tuple, tuple[tuple, Executable]] = {}


def probe(datcom: str | None, style: str | None, origin: tuple[str, int]) -> tuple[str, Executable]:
    """(this host's name, the DATCOM executable found here by the runner's rules), RunError when there is none
    — naming this host when this is not the sweep's own process (``origin``: its host and process id).
    Hashed once per process while the file stays the same (its inode, size and modification time): a
    worker does not read the executable again for every task."""
    key = (datcom, style, os.environ.get("DATCOMKIT_DATCOM"), os.environ.get("PATH"))
    host = socket.gethostname()
    known = _FOUND.get(key)
    if known is None or _signature(known[1].path) != known[0]:
        try:
            found = find_executable(datcom, style)
        except RunError as error:
            if (host, os.getpid()) == origin:
                raise
            raise RunError(f"on worker host {host}: {error}") from None
        known = _FOUND[key] = (_signature(found.path), found)
    return host, known[1]


def _signature(path: Path) -> tuple:
    try:
        stat = os.stat(path)
    except OSError:
        return ()
    return (stat.st_ino, stat.st_size, stat.st_mtime_ns)


def job_ends(points: int, workers: int | None) -> list[int]:
    """Where each job of a sweep of ``points`` points ends (the index after its last point): jobs of about
    :data:`CHUNK` points, as equal as can be and as many as a multiple of ``workers`` (a pool of that many, or
    this process: 1), so that no worker waits while another runs a last short job; ``workers`` None (an
    executor of unknown size): :data:`CHUNK` points each, the last one shorter."""
    if workers is None:
        return [*range(CHUNK, points, CHUNK), points]
    count = min(points, workers * max(1, round(points / (workers * CHUNK))))
    return [points * (i + 1) // count for i in range(count)]


def _tasks(card: Card, varies: Sequence[Vary], points: list[tuple], digest: str, cache: str | os.PathLike | None,
           timeout: float, ends: list[int], submit: Callable[[tuple[Task, ...]], None] | None = None,
           ) -> tuple[list[Task], list[References], int]:
    """Each point's task (its card text, its cached result when the cache has one), its card's references and
    how many points are cached; ``submit`` is given each job's tasks (the jobs ending at ``ends``) as soon as they
    are made."""
    from .card.writer import SharedGroups, write_card

    folder = None if cache is None else Path(cache)
    tasks, references, cached = [], [], 0
    lines = SharedGroups(card)  # the groups no spec sets are the card's own in every point
    starts = dict(zip(ends, [0, *ends]))  # a job's end -> its start
    for index, values in enumerate(points):
        point = card_at(card, varies, values)
        text = write_card(point, lines=lines)
        entry = _load(folder, text, digest, timeout) if folder is not None else None
        cached += entry is not None
        tasks.append(Task(index, text, entry))
        references.append(_references(point))
        if submit is not None and len(tasks) in starts:
            submit(tuple(tasks[starts[len(tasks)]:]))
    return tasks, references, cached


References = tuple[tuple[float | None, float | None, "LengthUnit"], ...]


def _references(card: Card) -> References:
    """Per case the card's (XCG, CBARR, DIM): None where the card gives none, or SCALE makes the printed
    values the ones to use."""
    out = []
    for case in card.effective():
        synths, optins = case.get("SYNTHS"), case.get("OPTINS")
        scaled = synths is not None and synths.SCALE not in (None, 1.0)
        xcg = None if synths is None or scaled else synths.XCG
        cbar = None if optins is None or scaled else optins.CBARR
        out.append((xcg, cbar, case.dim))
    return tuple(out)


def _gather(pool: Executor | None, futures: list[Future], tasks: list[Task], ends: list[int], job: Job, cache,
            progress) -> list[PointResult]:
    """Every task's result, in point order: those of the ``futures`` the tasks were submitted as to ``pool``, else
    (no pool) each job (ending at ``ends``) run here; each fresh one cached as it arrives."""
    results: list[PointResult] = []
    done = 0

    def take(batch: list[PointResult]) -> None:
        nonlocal done
        for point in batch:
            if job.keep_output and point.fresh:  # an executor's workers sent the output back: cached here
                _store(Path(cache), tasks[point.index].card_text, job, point.result)
            results.append(replace(point, result=replace(point.result, output_text=None)))
        done += len(batch)
        if progress is not None:
            progress(done)

    if pool is None:
        memo = PageMemo()  # this sweep's own: dropped with it
        for start, end in zip([0, *ends], ends):  # a job at a time, as a worker's: each cached as it is done
            take(run_job(replace(job, tasks=tuple(tasks[start:end])), memo))
    else:
        try:
            for future in as_completed(futures):
                take(future.result())
        except BaseException:  # an interrupt or a worker's error: the finished points are cached already
            _cancel(futures)
            raise
    results.sort(key=lambda r: r.index)
    return results


def _cancel(futures: list[Future]) -> None:
    for future in futures:
        future.cancel()


# A worker's pages read, kept from one task to the next: one per thread (a pool's worker process has one; a
# Dask worker runs tasks in several threads of one process, and a memo is not shared between threads).
_WORKER = threading.local()


def run_job(job: Job, memo: PageMemo | None = None) -> list[PointResult]:
    """The worker: each task of ``job`` run (or its cached output read again), read and flattened.

    The outputs are read with ``memo`` (None: this thread's own), which hands back the pages an earlier
    point printed the same (:mod:`datcomkit.output.memo`): most of a sweep's pages, at most points.
    """
    if memo is None:
        memo = getattr(_WORKER, "memo", None)
        if memo is None:
            memo = _WORKER.memo = PageMemo()
    executable = None
    if any(task.cached is None for task in job.tasks):
        host, executable = probe(job.datcom, job.style, job.origin)
        if executable.digest != job.digest:
            raise RunError(f"on worker host {host}: the DATCOM executable {executable.path} is not the one the sweep "
                           f"is keyed with (SHA-256 {executable.digest[:12]}... against {job.digest[:12]}...): give "
                           "every worker the same build")
    # Every run of the job first, then every reading: a reading right after a run of DATCOM took 1.2-1.5x as long
    # as in a row of readings, and DATCOM's runs ran slower between readings too (each leaves the CPU's caches cold
    # for the other: Freya's points, 8 at a time against 1, 11.5 against 12.6 ms a point, 8 turns).
    runs = [run_unread(task.card_text, executable, timeout=job.timeout) if task.cached is None else task.cached
            for task in job.tasks]
    points, previous = [], None
    for task, result in zip(job.tasks, runs):
        points.append(_point(task, result, job, memo, previous))
        if points[-1].cells is not None:
            previous = points[-1].cells
    return points


def _point(task: Task, result: RunResult, job: Job, memo: PageMemo, previous: Cells | None) -> PointResult:
    """A point's result (its run's, or the cache's), its output read and flattened (sharing the places of the
    ``previous`` point's cells when alike); a fresh one cached when the job writes the cache."""
    result, output = classified(result, f"<DATCOM output of sweep point {task.index}>", memo)
    if job.cache is not None and task.cached is None:
        _store(Path(job.cache), task.card_text, job, result)
    keep = job.keep_output and task.cached is None
    cells = None if output is None else Cells.of(output, memo).sharing(previous)
    return PointResult(task.index, result if keep else replace(result, output_text=None), cells, _printed(output),
                       task.cached is None)


def _printed(output: DatcomOutput | None) -> dict[tuple[int, str], tuple[float, float]]:
    """Per (case, configuration) the moment reference centre x and the longitudinal reference length printed."""
    out: dict[tuple[int, str], tuple[float, float]] = {}
    for case in output.cases if output is not None else ():
        for page in case.pages:
            if page.condition is not None:
                out.setdefault((case.number, page.configuration or ""), (page.condition.xmrc, page.condition.cbar))
    return out


# ---- the cache ------------------------------------------------------------------------------------------------

def cache_key(card_text: str, digest: str) -> str:
    """The name of a point's cache file (without its suffix): the SHA-256 of the executable's digest and the card
    text."""
    return hashlib.sha256(f"{digest}\n{card_text}".encode("utf-8")).hexdigest()


def _load(folder: Path, text: str, digest: str, timeout: float) -> RunResult | None:
    """The cached result of the card ``text``, or None: no entry, one that does not read (cut short, another
    format), or a timeout shorter than ``timeout``."""
    try:
        data = (folder / f"{cache_key(text, digest)}.point").read_bytes()
        end = data.index(b"\n")
        entry = json.loads(data[:end])
        if (entry.get("format") != CACHE_FORMAT or entry.get("version") != CACHE_VERSION or entry["card"] != text
                or entry["datcom_sha256"] != digest or entry["status"] not in STATUSES):
            return None
        length, output = entry["output_bytes"], data[end + 1:]
        if (len(output) != length) if length is not None else output:
            return None
        result = RunResult(entry["status"], None if length is None else output.decode("latin-1"), entry["message"],
                           entry["returncode"], float(entry["seconds"]), entry["style"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
    if result.status == "timed_out" and float(entry.get("timeout", 0.0)) < timeout:
        return None
    return result


def _store(folder: Path, text: str, job: Job, result: RunResult) -> None:
    """Write a point's entry whole (a temporary file renamed over it); a run stopped from outside is not kept."""
    if result.returncode in NOT_KEPT:
        return
    output = b"" if result.output_text is None else result.output_text.encode("latin-1")
    entry = {"format": CACHE_FORMAT, "version": CACHE_VERSION, "datcom_sha256": job.digest, "timeout": job.timeout,
             "status": result.status, "message": result.message, "returncode": result.returncode,
             "seconds": result.seconds, "style": result.style, "card": text,
             "output_bytes": None if result.output_text is None else len(output)}
    folder.mkdir(parents=True, exist_ok=True)
    data = json.dumps(entry).encode("utf-8") + b"\n" + output  # json.dumps escapes every newline: one line
    write_whole(folder / f"{cache_key(text, job.digest)}.point", lambda file: file.write(data))

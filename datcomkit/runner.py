"""Running the user's DATCOM on a card: each run in a folder of its own, with a timeout.

datcomkit ships no DATCOM: the user brings an executable, found by :func:`find_executable`
(``datcom=`` / ``--datcom``, else ``$DATCOMKIT_DATCOM``, else ``datcom`` on the PATH).  Builds
differ in how they are called and where they print; :data:`STYLES` names the three known:

- ``"argument"``: ``datcom CARD`` writes ``output.dat`` (the public rev. Jan 96 source built with
  gfortran: the corpus's Build A);
- ``"stdin"``: the PDAS-style build asks for the card's file name on standard input and writes
  ``for006.dat`` (or ``datcom.out``: the corpus's Build B);
- ``"datcomplus"``: DATCOM+'s ``datcom CARD.dcm`` writes ``CARD.out`` beside the card.

A style of None is detected on every run: the card's name is given both as the argument and on
standard input (a build ignores the one it does not read), and the style is that of the output
file the run leaves (:data:`OUTPUTS`).

Each run writes the card, unchanged, as ``<name>.dcm`` into a fresh temporary folder that holds
nothing else (DATCOM opens file names of at most 32 characters; it echoes the card's content,
never its name or folder, so the printed output is the same byte for byte), runs the executable
there in a process group of its own and kills the whole group when the timeout passes; the
folder is removed afterwards.  What DATCOM gave is a :class:`RunResult`, classified with the
output reader (:func:`classify`): DATCOM's failures are statuses, never exceptions; only
datcomkit's own problems (no executable, one that cannot be started) raise :class:`RunError`.
:func:`run` is the verb: the output read, or :class:`RunError` naming the card.
"""

from __future__ import annotations

import hashlib
import os
import re
import select
import shutil
import signal
import subprocess
import tempfile
import threading
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Literal

from .errors import RunError
from .sizes import MAX_INPUT_BYTES

if TYPE_CHECKING:
    from .card import Card
    from .output import DatcomOutput, PageMemo

Style = Literal["argument", "stdin", "datcomplus"]
Status = Literal["ok", "rejected", "crashed", "timed_out", "unfinished"]
STYLES: tuple[str, ...] = ("argument", "stdin", "datcomplus")
ENVIRONMENT = "DATCOMKIT_DATCOM"  # the variable naming the executable when none is given
PROGRAM = "datcom"  # the name looked for on the PATH last

# Seconds a run may take before its processes are killed.  The slowest card of the corpus
# (OpenPost_rocket, 4 cases x 36 pages) runs in 0.12 s and most in 5-20 ms with the public
# source built by ../shared/datcom/build.sh; 60 s is 500 times that, room for a slower build or a
# machine busy with a sweep's parallel runs, while a DATCOM that loops for ever (or waits on a
# terminal for input) is stopped within a minute.
DEFAULT_TIMEOUT = 60.0

# The files a run may leave its printed output in, with the style that writes each, in the order
# detection takes them when several are there; "{stem}" is the card's file name without ".dcm".
OUTPUTS: tuple[tuple[str, Style], ...] = (("output.dat", "argument"), ("for006.dat", "stdin"),
                                         ("datcom.out", "stdin"), ("{stem}.out", "datcomplus"))
CARD_STEM = 28  # characters of the card's file name before ".dcm": 32 in all, DATCOM's longest
QUOTED = 3  # lines of DATCOM's own messages a status message quotes
STDERR_CHARACTERS = 300  # of a crashed run's standard error, quoted in its message
# DATCOM's last line, as grammars/out.lark's END_OF_JOB has it: asked only of a text the reader refused.
_END_OF_JOB = re.compile(r"^1 END OF JOB\.", re.MULTILINE)
READ_STATUSES = ("ok", "rejected", "unfinished")  # the statuses of a clean exit, which its output decides


@dataclass(frozen=True)
class Executable:
    """A DATCOM executable: its absolute ``path``, the calling ``style`` (None: detected on every run)
    and ``digest``, the SHA-256 (hex) of its bytes, which changes when the program does (for caches)."""

    path: Path
    style: Style | None
    digest: str


@dataclass(frozen=True)
class RunResult:
    """What one run of DATCOM gave (plain values: it crosses process pools).

    ``status``: "ok" (DATCOM finished and reported no error), "rejected" (it finished, but said it
    rejected the card or ran no case: the output's error diagnostics), "crashed" (a non-zero exit
    status, a signal, or no output file), "timed_out" (killed after the timeout), "unfinished" (an
    output without DATCOM's ``1 END OF JOB.``: it stopped on its own, or was cut).
    ``output_text``: the printed output as DATCOM wrote it (bytes as Latin-1: ``encode("latin-1")``
    gives the file back), None when it wrote none.  ``message``: why, in DATCOM's words where it gave
    any ("" when ok).  ``returncode``: the exit status (negative: the signal; None when killed after
    the timeout).  ``seconds``: wall time of the run.  ``style``: the calling style used or detected
    (None when no output file told it).
    """

    status: Status
    output_text: str | None
    message: str
    returncode: int | None
    seconds: float
    style: str | None


# What each failing status says after "DATCOM ", in a RunError.
VERBS = {"rejected": "rejected the card", "crashed": "crashed", "timed_out": "timed out",
         "unfinished": "did not finish its output"}


def find_executable(explicit: str | os.PathLike | None = None, style: str | None = None) -> Executable:
    """The DATCOM executable: ``explicit``, else ``$DATCOMKIT_DATCOM``, else ``datcom`` on the PATH.

    ``style`` is one of :data:`STYLES`, or None to detect it on every run.  Raises :class:`RunError`
    when none of the three places names one, or the one named is missing, not a regular file or not
    executable.
    """
    style = _style(style)
    if explicit is not None and str(explicit):
        where, path = "given as the DATCOM executable (datcom= / --datcom)", str(explicit)
    elif os.environ.get(ENVIRONMENT):
        where, path = f"named by ${ENVIRONMENT} as the DATCOM executable", os.environ[ENVIRONMENT]
    else:
        found = shutil.which(PROGRAM)
        if found is None:
            raise RunError(f"no DATCOM executable: none given (datcom=EXE in Python, --datcom EXE on the command "
                           f"line), ${ENVIRONMENT} is not set, and no `{PROGRAM}` on the PATH; datcomkit ships no "
                           "DATCOM: bring your own (e.g. the public USAF source built with gfortran)")
        where, path = f"`{PROGRAM}` found on the PATH", found
    path = os.path.abspath(os.path.expanduser(path))  # the runs start in folders of their own
    if not os.path.exists(path):
        raise RunError(f"no such file ({where})", file=path)
    if not os.path.isfile(path):
        raise RunError(f"not a regular file ({where})", file=path)
    if not os.access(path, os.X_OK):
        raise RunError(f"not executable ({where}): chmod +x it, or give another", file=path)
    return Executable(path=Path(path), style=style, digest=_digest(path))


def _style(style: str | None) -> Style | None:
    if style is not None and style not in STYLES:
        raise RunError(f"calling style {style!r}: choose {', '.join(STYLES)} (or None: detected on every run)")
    return style  # type: ignore[return-value]


def _digest(path: str) -> str:
    sha = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            sha.update(block)
    return sha.hexdigest()


def run_text(card_text: str, executable: Executable, *, timeout: float = DEFAULT_TIMEOUT,
             name: str = "card") -> RunResult:
    """Run DATCOM on ``card_text`` (written as Latin-1, as DATCOM reads bytes) in a folder of its own.

    ``name`` is the card file's name there (``<name>.dcm``: letters, digits, ``_`` and ``-`` kept, at
    most 28 characters; DATCOM+ names its output after it).  ``timeout`` in seconds.  DATCOM's
    failures are the result's status; :class:`RunError` only when the executable cannot be started
    or the text holds a character Latin-1 has not.
    """
    return classified(run_unread(card_text, executable, timeout=timeout, name=name), f"<DATCOM output of {name}>")[0]


def run_unread(card_text: str, executable: Executable, *, timeout: float = DEFAULT_TIMEOUT,
               name: str = "card") -> RunResult:
    """DATCOM's run of ``card_text`` as :func:`run_text` makes it, its printed output not read yet: a run that
    exited 0 and printed an output is "ok" until :func:`classified` reads it.  (A sweep runs a few points
    first and reads them after: runs and reads taking turns slow each other down.)"""
    return _run(_encoded(card_text), executable, timeout=timeout, name=name)


def classified(result: RunResult, source: str | None = None,
               memo: PageMemo | None = None) -> tuple[RunResult, DatcomOutput | None]:
    """``result`` with the status and message its printed output gives (:func:`classify`), and the output read;
    as it is, with None, when it has no output to read (a crash, a timeout, no output file).

    The output is read when DATCOM exited 0 after printing it: the status "ok" of :func:`run_unread`, or one
    an earlier reading gave (rejected, unfinished: a cached result is read again as a fresh one would be).
    ``source`` and ``memo`` as :func:`~datcomkit.output.reads_out` takes them.
    """
    if result.output_text is None or result.status not in READ_STATUSES:
        return result, None
    status, message, output = classify(result.output_text, source, memo)
    return replace(result, status=status, message=message), output


@dataclass(frozen=True)
class Execution:
    """One run of DATCOM on a card: ``card`` (its name in messages), the :class:`RunResult` and the
    output read (None unless DATCOM finished an output the reader could read)."""

    card: str
    result: RunResult
    output: DatcomOutput | None

    def checked(self) -> DatcomOutput:
        """The output, or :class:`RunError` naming the card with the status and DATCOM's message.

        A card DATCOM rejected gives its output (its diagnostics say why) when the output holds a
        case, else the error too.
        """
        if self.output is not None and self.result.status in ("ok", "rejected"):
            return self.output
        raise RunError(f"DATCOM {VERBS.get(self.result.status, self.result.status)}: {self.result.message}",
                       file=self.card)


def execute(card: str | os.PathLike | Card, executable: Executable, *, timeout: float = DEFAULT_TIMEOUT,
            source: str | None = None, memo: PageMemo | None = None) -> Execution:
    """Run DATCOM on ``card`` and read its output (see :func:`run` for ``card``); ``source`` names the
    output in its diagnostics (default ``<DATCOM output of CARD>``); ``memo`` as
    :func:`~datcomkit.output.reads_out` takes it."""
    label, data, name = _card(card)
    result, output = classified(_run(data, executable, timeout=timeout, name=name),
                                source or f"<DATCOM output of {label}>", memo)
    return Execution(card=label, result=result, output=output)


def run(card: str | os.PathLike | Card, *, datcom: str | os.PathLike | Executable | None = None,
        style: str | None = None, timeout: float = DEFAULT_TIMEOUT, source: str | None = None) -> DatcomOutput:
    """Run the user's DATCOM on ``card`` and return its printed output, read.

    ``card`` is a path (a ``str`` without a newline, or a path object: the file's bytes are passed
    unchanged, so the output is what DATCOM prints for that file, byte for byte), a :class:`Card`
    (written by :func:`~datcomkit.card.write_card`: its echo differs from the file's; so may the last
    printed digit of a few values, as DATCOM's own number reading rounds "0.70" and "0.7" apart) or
    card text (a ``str`` with a newline).  ``datcom`` and ``style`` as :func:`find_executable` takes
    them (or an :class:`Executable`; ``style`` then replaces its own when given); ``timeout`` in
    seconds.  ``source`` names the output in its diagnostics (default ``<DATCOM output of CARD>``).

    A card DATCOM rejected returns its output: its diagnostics (severity error) say why.  Raises
    :class:`RunError` naming the card (its path, ``<Card>`` or ``<card text>``) when DATCOM crashed,
    timed out, did not finish its output or ran no case at all.
    """
    if isinstance(datcom, Executable):
        executable = datcom if style is None else replace(datcom, style=_style(style))
    else:
        executable = find_executable(datcom, style)
    return execute(card, executable, timeout=timeout, source=source).checked()


def _card(card) -> tuple[str, bytes, str]:
    """``card`` as (its name in messages, its bytes, the stem of its file in the run's folder)."""
    from .card import Card, write_card

    if isinstance(card, Card):
        return "<Card>", _encoded(write_card(card)), "card"
    if isinstance(card, str) and "\n" in card:
        return "<card text>", _encoded(card), "card"
    if isinstance(card, (str, os.PathLike)):
        from .sizes import read_bytes

        try:
            return str(card), read_bytes(card, "DATCOM input card"), Path(card).stem
        except OSError as error:
            raise RunError(error.strerror or str(error), file=str(card)) from None
    raise TypeError(f"run(card): a path, a Card or card text, not {type(card).__name__}")


def _encoded(text: str) -> bytes:
    try:
        return text.encode("latin-1")
    except UnicodeEncodeError as error:
        line = text.count("\n", 0, error.start) + 1
        column = error.start - (text.rfind("\n", 0, error.start) + 1) + 1
        raise RunError(f"{text[error.start]!r} is not a character DATCOM reads (cards are ASCII)",
                       file="<card text>", line=line, column=column) from None


def card_file_name(name: str) -> str:
    """The card's file name in a run's folder: ``name`` made of letters, digits, ``_`` and ``-``, at most
    :data:`CARD_STEM` characters, and ``.dcm`` (``datcom`` itself would be the PDAS build's output)."""
    stem = re.sub(r"[^A-Za-z0-9_-]+", "_", name).strip("_")[:CARD_STEM] or "card"
    return ("card" if stem.lower() == "datcom" else stem) + ".dcm"


def _run(data: bytes, executable: Executable, *, timeout: float, name: str) -> RunResult:
    """Run ``executable`` on the card ``data`` in a fresh folder (its output not read: :func:`run_unread`)."""
    card = card_file_name(name)
    folder = tempfile.mkdtemp(prefix="datcomkit-run-")
    try:
        Path(folder, card).write_bytes(data)
        command = [str(executable.path)] + ([] if executable.style == "stdin" else [card])
        returncode, seconds, said = _start(command, folder, card, timeout, executable)
        found = _output_file(folder, card, executable.style)
        text = None
        if found is not None:
            size = os.path.getsize(found[0])
            text = None if size > MAX_INPUT_BYTES else Path(found[0]).read_bytes().decode("latin-1")
        style = found[1] if found is not None else executable.style
        if returncode is None:
            return RunResult("timed_out", text, f"still running after {timeout:g} s (timeout= / --timeout gives "
                             "more); its processes were killed", None, seconds, style)
        if returncode != 0:
            return RunResult("crashed", text, _exit_words(returncode) + _quoted(said), returncode, seconds, style)
        if found is None:
            return RunResult("crashed", None, "it exited 0 but wrote no printed output (looked for "
                             f"{_looked_for(card, executable.style)})" + _quoted(said), returncode, seconds, None)
        if text is None:
            return RunResult("crashed", None, f"its output {os.path.basename(found[0])} is {size / 2 ** 20:.0f} MiB, "
                             f"more than the {MAX_INPUT_BYTES / 2 ** 20:g} MiB datcomkit reads", returncode,
                             seconds, style)
        return RunResult("ok", text, "", returncode, seconds, style)  # "ok" until classified() reads it
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _start(command: list[str], folder: str, card: str, timeout: float,
           executable: Executable) -> tuple[int | None, float, str]:
    """Run ``command`` in ``folder``, the card's name on its standard input; (exit status or None when
    killed after ``timeout``, seconds, the tail of its standard error, or of its output when it wrote no
    error)."""
    with tempfile.TemporaryFile() as stdout, tempfile.TemporaryFile() as stderr:
        started = time.perf_counter()
        try:
            process = subprocess.Popen(command, cwd=folder, stdin=subprocess.PIPE, stdout=stdout, stderr=stderr,
                                       start_new_session=True)  # its own process group, killed as one
        except OSError as error:
            raise RunError(f"cannot be run: {error.strerror or error}", file=str(executable.path)) from None
        try:
            try:
                process.stdin.write(card.encode() + b"\n")
                process.stdin.close()
            except BrokenPipeError:  # it exited without reading: its exit status says the rest
                pass
            returncode = _wait(process, timeout)
        finally:
            _kill_group(process)
        seconds = time.perf_counter() - started
        said = _tail(stderr) or _tail(stdout)  # a build that reports on standard output says it there
        return returncode, seconds, said


def _wait(process: subprocess.Popen, timeout: float) -> int | None:
    """The exit status of ``process``, or None when it still ran after ``timeout`` seconds (the caller kills its
    group: :func:`_kill_group`).

    Popen.wait with a timeout polls, sleeping 0.5, 1, 2, 4 ... ms between looks, which added 2.5-8 ms to
    every run of a few milliseconds (a third of a sweep point's time).  On Linux the process's pidfd is
    waited on with the timeout (no thread); elsewhere a timer thread kills the group at the timeout while
    this one blocks in wait() (~0.2 ms a run to start and stop).
    """
    try:
        pidfd = os.pidfd_open(process.pid)
    except (AttributeError, OSError):  # not Linux (3.9+, kernel 5.3+)
        pidfd = None
    if pidfd is not None:
        try:
            ready = select.poll()
            ready.register(pidfd, select.POLLIN)
            if not ready.poll(timeout * 1000.0):  # still running
                return None
        finally:
            os.close(pidfd)
        return process.wait()
    expired = threading.Event()
    timer = threading.Timer(timeout, _expire, (process, expired))
    timer.start()
    try:
        returncode = process.wait()
    finally:
        timer.cancel()
    return None if expired.is_set() else returncode


def _tail(file) -> str:
    """The last 4 kB written to ``file``, as text."""
    file.seek(max(0, file.seek(0, os.SEEK_END) - 4096))
    return file.read().decode("utf-8", "replace")


def _expire(process: subprocess.Popen, expired: threading.Event) -> None:
    """The timeout passed: say so, and kill the run's process group (its wait() then returns)."""
    expired.set()
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):  # it ended as the timer fired
        pass


def _kill_group(process: subprocess.Popen) -> None:
    """Kill what is left of the run's process group (a timed-out DATCOM, or what it started), and reap it."""
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):  # nothing left of the group
        pass
    process.wait()


def _output_file(folder: str, card: str, style: str | None) -> tuple[str, Style] | None:
    """The printed output the run left, with the style that writes it: of ``style``'s files, or (style None)
    the first of :data:`OUTPUTS` present."""
    stem = card[:-len(".dcm")]
    for pattern, writer in OUTPUTS:
        path = os.path.join(folder, pattern.format(stem=stem))
        if (style is None or style == writer) and os.path.isfile(path):
            return path, writer
    return None


def _looked_for(card: str, style: str | None) -> str:
    stem = card[:-len(".dcm")]
    return ", ".join(pattern.format(stem=stem) for pattern, writer in OUTPUTS if style in (None, writer))


def _exit_words(code: int) -> str:
    if code < 0:
        return f"killed by signal {_signal_name(-code)}"
    words = f"exit status {code}"
    if code > 128 and _signal_name(code - 128) != str(code - 128):
        words += f" (128 + {code - 128}: {_signal_name(code - 128)}, as a shell reports a signal)"
    return words


def _signal_name(number: int) -> str:
    try:
        return signal.Signals(number).name
    except ValueError:
        return str(number)


def _quoted(text: str) -> str:
    """``; it said: ...`` with the last lines the run printed that are not a backtrace."""
    lines = [line.strip() for line in text.splitlines()
             if line.strip() and not re.match(r"#\d+ |Backtrace|Error termination", line.strip())]
    if not lines:
        return ""
    said = " / ".join(lines[-QUOTED:])
    if len(said) > STDERR_CHARACTERS:
        said = "..." + said[-STDERR_CHARACTERS:]
    return f"; it said: {said}"


def classify(text: str, source: str | None = None,
             memo: PageMemo | None = None) -> tuple[Status, str, DatcomOutput | None]:
    """The status of a printed output DATCOM wrote and exited 0 after, its message and the output read.

    Read with the output reader: an output without ``1 END OF JOB.`` is "unfinished"; one with error
    diagnostics (DATCOM's ILLEGAL CONTROL CARD, CASE NOT RUN, CASE ABORTED) or no case the reader
    can read is "rejected"; else "ok".
    """
    from .errors import OutputError, Severity
    from .output import reads_out

    try:
        output = reads_out(text, source=source, memo=memo)
    except OutputError as error:
        where = f"output line {error.line}: " if error.line is not None else ""
        if _END_OF_JOB.search(text):
            return "rejected", f"it ran no case ({where}{error.message})", None
        return "unfinished", f"no '1 END OF JOB.', and the reader stopped at {where}{error.message}", None
    errors = [d for d in output.diagnostics if d.severity is Severity.ERROR]
    if not output.finished:
        said = _said(errors) or _said([d for d in output.diagnostics if d.line is not None][-1:])
        return "unfinished", f"no '1 END OF JOB.' (DATCOM stopped, or the file is cut){said}", output
    if errors:
        return "rejected", _said(errors).removeprefix("; "), output
    return "ok", "", output


def _said(diagnostics) -> str:
    """DATCOM's own messages among ``diagnostics``, quoted with their output lines (at most :data:`QUOTED`)."""
    own = [d for d in diagnostics if d.message.startswith("DATCOM: ")] or list(diagnostics)
    lines: dict[str, list[int | None]] = {}  # the same message on several lines is quoted once
    for diagnostic in own:
        lines.setdefault(diagnostic.message.removeprefix("DATCOM: "), []).append(diagnostic.line)
    quoted = [f"output line{'s' if len(at) > 1 else ''} {', '.join(map(str, at))}: {message}"
              for message, at in list(lines.items())[:QUOTED]]
    more = f" (and {len(lines) - QUOTED} more)" if len(lines) > QUOTED else ""
    return "; " + "; ".join(quoted) + more if quoted else ""

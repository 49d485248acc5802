"""The benchmark suite: every figure of BENCHMARKS.md, measured in one run, printed as one table.

Usage: python bench/run.py [--corpus DIR] [--repeat N] [--quick]

Figures (targets in brackets):
  parse          read_out MB/s over the corpus, and the regex + float baseline   [>= 0.70x]
  cold start     on a regular install (a wheel of this tree in a fresh venv, byte-compiled):
                 `datcomkit --help` against `python -c "import click"`                  [<= 1.5x]
                 one `datcomkit convert` of freya.out (all targets) against a process
                 that only imports the packages convert needs and does the least of
                 their work (the floor)                                                 [<= 1.3x]
  corpus         the whole corpus converted to all targets, --jobs 1 and --jobs 2
  evaluation     ns per evaluation of all six coefficients: emitted C (gcc -O2),
                 emitted Python (and its batch function, ns per state of 10,000),
                 and one JSBSim time step of the same aircraft    [C <= 50 ns, Python <= 5250 ns]
  memory         peak RSS of reading, compiling and emitting the largest output
--quick skips the corpus conversions (the slowest lines).
"""

from __future__ import annotations

import argparse
import gc
import importlib.util
import os
import shutil
import statistics
import subprocess
import sys
import sysconfig
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "bench"))

from parse import measure, outputs  # noqa: E402

import datcomkit  # noqa: E402

FREYA = REPO / "samples" / "freya.out"
FREYA_AIRFRAME = REPO / "samples" / "freya.toml"
CLI = [sys.executable, "-m", "datcomkit"]
# The module emitted for Freya before issue 16 (a linear search of each table's axes), timed in the same run.
PYTHON_BEFORE = REPO / "bench" / "baseline" / "freya_aero_per_table_search.py"

DRIVER = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
#include "freya_aero.h"
int main(void)
{
    const long n = %(n)d;
    freya_state s = {0.0, 0.01, 0.1, 0.05, -0.02, 13.59, 0.04, 0.0};
    freya_controls c = {0.02, -0.01};
    freya_coefficients k;
    double sink = 0.0;
    struct timespec t0, t1;
    long i;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (i = 0; i < n; i++) {
        s.alpha = -0.1 + 0.45 * (double)(i %% 1000) / 1000.0;
        freya_coefficients_at(&s, &c, &k);
        sink += k.CL + k.CD + k.Cm + k.CY + k.Cl + k.Cn;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("%%.3f %%g\n", ((t1.tv_sec - t0.tv_sec) * 1e9 + (t1.tv_nsec - t0.tv_nsec)) / n, sink);
    return 0;
}
"""


def row(name: str, value: str, unit: str, target: str = "", note: str = "") -> tuple[str, ...]:
    return (name, value, unit, target, note)


def parse_rows(files: list[Path], repeat: int) -> list[tuple[str, ...]]:
    megabytes, t_read, t_base = measure(files, repeat)
    ratio = t_base / t_read
    return [row("read_out", f"{megabytes / t_read:.1f}", "MB/s", note=f"{len(files)} files, {megabytes:.2f} MB"),
            row("regex + float baseline", f"{megabytes / t_base:.1f}", "MB/s"),
            row("read_out / baseline", f"{ratio:.2f}", "x", ">= 0.70", "ok" if ratio >= 0.7 else "MISSED")]


def timed_together(commands: dict[str, tuple[list[str], dict[str, str]]], repeat: int, cwd: Path) -> dict[str, float]:
    """The median wall time of each of ``commands`` (name: (argv, environment)), ``repeat`` fresh processes each.

    One untimed run of each first (it fills the per-user caches and the page cache); then the
    commands take turns, one run each per round, so that a target and its floor see the same
    machine (it drifts within a run: see BENCHMARKS.md).
    """
    for command, environment in commands.values():
        subprocess.run(command, cwd=cwd, env=environment, check=True, capture_output=True)
    times: dict[str, list[float]] = {name: [] for name in commands}
    for _ in range(repeat):
        for name, (command, environment) in commands.items():
            start = time.perf_counter()
            subprocess.run(command, cwd=cwd, env=environment, check=True, capture_output=True)
            times[name].append(time.perf_counter() - start)
    return {name: statistics.median(values) for name, values in times.items()}


def regular_install(scratch: Path) -> tuple[Path, Path]:
    """This tree installed as a user installs it: (its python, its ``datcomkit`` console script).

    A wheel of a copy of the tree (``pip wheel --no-deps``; the copy keeps ``build/`` out of the
    clone), installed with ``--no-deps`` into a fresh venv under ``scratch`` (``venv
    --without-pip``; pip of this Python installs into it with ``--python``), every module
    byte-compiled (``compileall``).  The dependencies are this Python's own: a ``.pth`` file in
    the venv names this Python's site-packages, whose ``.pth`` files (the editable install's
    finder) are not run.  CalledProcessError where it cannot be made.
    """
    source = scratch / "source"
    source.mkdir(parents=True)
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(REPO / name, source / name)
    for name in ("datcomkit", "grammars", "templates"):
        shutil.copytree(REPO / name, source / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    isolation = [] if importlib.util.find_spec("setuptools") is None else ["--no-build-isolation"]
    subprocess.run([sys.executable, "-m", "pip", "wheel", str(source), "--no-deps", *isolation, "-q",
                    "-w", str(scratch / "wheel")], check=True, capture_output=True)
    venv = scratch / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, capture_output=True)
    python = venv / "bin" / "python"
    wheel, = (scratch / "wheel").glob("datcomkit-*.whl")
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "-q", str(wheel)],
                   check=True, capture_output=True)
    site = Path(subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                               check=True, capture_output=True, text=True).stdout.strip())
    (site / "datcomkit-dependencies.pth").write_text(sysconfig.get_path("purelib") + "\n")
    subprocess.run([str(python), "-m", "compileall", "-q", str(site / "datcomkit")], check=True, capture_output=True)
    return python, venv / "bin" / "datcomkit"


# The floor under a cold conversion: the packages convert runs on imported (tomllib reads the
# airframe file), one pydantic model validated and one jinja2 template rendered: the least of
# their work a conversion cannot do without.  Started with one OpenBLAS thread, as the command
# line starts itself.
PACKAGES_ONLY = """
import tomllib
import click, jinja2, lark, numpy, pydantic
class Model(pydantic.BaseModel):
    x: int
Model(x=1)
jinja2.Environment().from_string("{{ x }}").render(x=1)
"""
PACKAGES = "click, jinja2, lark, numpy, pydantic, tomllib imported, 1 model, 1 template"
# Between the floor and a conversion: datcomkit's own modules that convert runs imported (their
# ~70 pydantic classes created, their regular expressions compiled), nothing read or written.
OWN_MODULES = """
import datcomkit.cli, datcomkit.convert, datcomkit.output.kinds, datcomkit.output.reader
import datcomkit.derive.airframe, datcomkit.aero.compiler, datcomkit.derive.trim, datcomkit.derive.linearize
import datcomkit.targets.python, datcomkit.targets.c, datcomkit.targets.jsbsim, datcomkit.targets.statespace
"""


# Which model classes a conversion validates (their validators pydantic builds on first use): printed by a child
# that converts freya.out in-process and looks at every datcomkit model class before and after.
VALIDATED = """
import sys
import pydantic
import datcomkit.cli
from datcomkit.convert import convert_one
def classes():
    return {(m.__name__, name) for m in list(sys.modules.values()) if getattr(m, "__name__", "").startswith("datcomkit")
            for name, v in vars(m).items() if isinstance(v, type) and issubclass(v, pydantic.BaseModel)
            and v.__module__ == m.__name__ and v.__pydantic_complete__}
before = classes()
convert_one(sys.argv[1], ["python", "c", "jsbsim", "statespace"], sys.argv[2], {})
for module, name in sorted(classes() - before):
    print(module, name)
"""
# The modules of OWN_MODULES and, of the classes VALIDATED printed, each one's validator built: pydantic's part of
# a conversion (class creation and validator building) with none of the conversion's own work.
WITH_VALIDATORS = OWN_MODULES + """
import importlib, sys
for line in sys.argv[1].splitlines():
    module, name = line.split()
    getattr(importlib.import_module(module), name).model_rebuild()
"""

# A conversion's own work with its start-up paid: freya.out converted to every target in one process, again and
# again; the fastest of the later runs printed (seconds).  The floor plus this is what a cold convert would take
# if starting cost nothing beyond the packages' imports.
WARM = """
import sys, time
from datcomkit.convert import convert_one
seconds = []
for _ in range(6):
    start = time.perf_counter()
    result = convert_one(sys.argv[1], ["python", "c", "jsbsim", "statespace"], sys.argv[2], {})
    seconds.append(time.perf_counter() - start)
    assert result.error is None, result.error
print(min(seconds[1:]))
"""


def verdict(ratio: float, limit: float) -> str:
    return "ok" if ratio <= limit else "MISSED"


def cold_rows(repeat: int, scratch: Path) -> list[tuple[str, ...]]:
    try:
        python, script = regular_install(scratch / "install")
    except (subprocess.CalledProcessError, ValueError) as error:
        why = (getattr(error, "stderr", None) or b"").decode(errors="replace").strip().splitlines()
        return [row("cold start", "-", "s", note="no regular install: " + (why[-1] if why else str(error)))]
    cache = scratch / "cache"  # the per-user caches of this run alone, filled by the untimed first runs
    environment = dict(os.environ, XDG_CACHE_HOME=str(cache))
    one_thread = dict(environment)
    for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
        one_thread.setdefault(name, "1")
    convert = [str(script), "convert", str(FREYA), "-a", str(FREYA_AIRFRAME), "-o", str(scratch / "cold")]
    validated = subprocess.run([str(python), "-c", VALIDATED, str(FREYA), str(FREYA_AIRFRAME)], env=one_thread,
                               check=True, capture_output=True, text=True).stdout.strip()
    t = timed_together({
        "click": ([str(python), "-c", "import click"], environment),
        "help": ([str(script), "--help"], environment),
        "import": ([str(python), "-c", "import datcomkit"], environment),
        "floor": ([str(python), "-c", PACKAGES_ONLY], one_thread),
        "modules": ([str(python), "-c", OWN_MODULES], one_thread),
        "validators": ([str(python), "-c", WITH_VALIDATORS, validated], one_thread),
        "convert": (convert, environment),
    }, repeat, scratch)
    warm = statistics.median(float(subprocess.run([str(python), "-c", WARM, str(FREYA), str(FREYA_AIRFRAME)],
                                                  env=one_thread, cwd=scratch, check=True, capture_output=True,
                                                  text=True).stdout) for _ in range(repeat))
    help_ratio, convert_ratio = t["help"] / t["click"], t["convert"] / t["floor"]
    allowed = 0.3 * t["floor"] - warm  # what 1.3x the floor leaves for a start beyond the packages' imports
    installed = f"regular install, median of {repeat}"
    return [row("python -c 'import click'", f"{t['click']:.3f}", "s", note=installed),
            row("datcomkit --help", f"{t['help']:.3f}", "s"),
            row("datcomkit --help / import click", f"{help_ratio:.2f}", "x", "<= 1.5", verdict(help_ratio, 1.5)),
            row("python -c 'import datcomkit'", f"{t['import']:.3f}", "s"),
            row("the packages alone (floor)", f"{t['floor']:.3f}", "s", note=PACKAGES),
            row("datcomkit's modules of convert imported", f"{t['modules']:.3f}", "s",
                note=f"nothing run: {t['modules'] / t['floor']:.2f}x the floor, the rest of convert is its work"),
            row("  and the validators a conversion builds", f"{t['validators']:.3f}", "s",
                note=f"{len(validated.splitlines())} models' validators built: {t['validators'] / t['floor']:.2f}x the "
                     "floor, pydantic's part of a conversion with none of its work"),
            row("convert freya.out in a warm process", f"{warm:.3f}", "s",
                note=f"the work alone, start-up paid: the floor and it are {(t['floor'] + warm) / t['floor']:.2f}x the "
                     f"floor, so 1.3x leaves {allowed * 1e3:.0f} ms for the start (imports, classes, validators, "
                     f"parsers, templates), which took {(t['convert'] - t['floor'] - warm) * 1e3:.0f} ms here"),
            row("cold convert freya.out, all targets", f"{t['convert']:.3f}", "s",
                note="the output folder of the previous run replaced"),
            row("cold convert / the packages alone", f"{convert_ratio:.2f}", "x", "<= 1.3",
                verdict(convert_ratio, 1.3))]


def corpus_rows(corpus: Path, scratch: Path) -> list[tuple[str, ...]]:
    rows = []
    count = len(outputs(corpus))
    for jobs in (1, 2):
        start = time.perf_counter()
        subprocess.run([*CLI, "convert", str(corpus), "--to", "all", "-o", str(scratch / f"corpus{jobs}"),
                        "--jobs", str(jobs)], capture_output=True, check=False)
        seconds = time.perf_counter() - start
        rows.append(row(f"corpus convert --jobs {jobs}", f"{seconds:.2f}", "s",
                        note=f"{count} outputs, {seconds / count * 1e3:.0f} ms each"))
    return rows


def evaluation_rows(scratch: Path) -> list[tuple[str, ...]]:
    import numpy as np

    model = datcomkit.compile(FREYA, FREYA_AIRFRAME)
    rows = []
    gcc = shutil.which("gcc")
    if gcc:
        folder = scratch / "c"
        folder.mkdir()
        for name, text in datcomkit.emit(model, "c").items():
            (folder / name).write_text(text)
        (folder / "driver.c").write_text(DRIVER % {"n": 5_000_000})
        subprocess.run([gcc, "-std=c99", "-O2", "-o", "driver", "driver.c", "freya_aero.c", "-lm"], cwd=folder,
                       check=True)
        ns = min(float(subprocess.run(["./driver"], cwd=folder, capture_output=True, text=True,
                                      check=True).stdout.split()[0]) for _ in range(3))
        rows.append(row("emitted C, six coefficients", f"{ns:.1f}", "ns/eval", "<= 50", "ok" if ns <= 50 else "MISSED"))
    else:
        rows.append(row("emitted C, six coefficients", "-", "ns/eval", "<= 50", "gcc not found"))
    (name, text), = datcomkit.emit(model, "python").items()
    (scratch / name).write_text(text)
    module, before = python_module(scratch / name, "freya_bench"), python_module(PYTHON_BEFORE, "freya_before")
    times: dict[str, list[float]] = {"now": [], "before": []}
    for _ in range(3):  # the two take turns: they see the same machine
        for label, evaluated in (("now", module), ("before", before)):
            times[label].append(evaluation_ns(evaluated, 20_000))
    python_ns, before_ns = min(times["now"]), min(times["before"])
    speedup = before_ns / python_ns  # issue 16: at least 4x faster than the per-table search
    rows.append(row("emitted Python, six coefficients", f"{python_ns:.0f}", "ns/eval", ">= 4x",
                    f"{'ok' if speedup >= 4 else 'MISSED'}, {speedup:.1f}x faster than the module emitted before "
                    f"issue 16 ({before_ns:.0f} ns in this run: {PYTHON_BEFORE.relative_to(REPO)})"))
    states = 10_000
    alpha = np.array([-0.1 + 0.45 * (i % 1000) / 1000 for i in range(states)])
    batch_s = min(seconds_of(lambda: module.coefficients_batch(alpha=alpha, beta=0.01, p=0.1, q=0.05, r=-0.02,
                                                              V=13.59, mach=0.04, delta_e=0.02, delta_a=-0.01))
                  for _ in range(5))
    rows.append(row("emitted Python batch, 10,000 states", f"{batch_s / states * 1e9:.0f}", "ns/state",
                    note="coefficients_batch(), numpy arrays in and out"))
    rows.append(jsbsim_row(model, scratch))
    return rows


def python_module(path: Path, name: str):
    """The Python module at ``path``, imported as ``name``."""
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def evaluation_ns(module, n: int) -> float:
    """ns per call of an emitted module's coefficients() over ``n`` states of Freya's range."""
    start = time.perf_counter()
    for i in range(n):
        module.coefficients(alpha=-0.1 + 0.45 * (i % 1000) / 1000, beta=0.01, p=0.1, q=0.05, r=-0.02, V=13.59,
                            mach=0.04, delta_e=0.02, delta_a=-0.01)
    return (time.perf_counter() - start) / n * 1e9


def seconds_of(work) -> float:
    """The wall time of one call of ``work`` [s]."""
    start = time.perf_counter()
    work()
    return time.perf_counter() - start


def jsbsim_row(model, scratch: Path) -> tuple[str, ...]:
    try:
        import jsbsim
    except ImportError:
        return row("JSBSim time step", "-", "ns/step", note="jsbsim not installed")
    root = scratch / "jsbsim"
    for relative, text in datcomkit.emit(model, "jsbsim").items():
        (root / relative).parent.mkdir(parents=True, exist_ok=True)
        (root / relative).write_text(text)
    os.environ.setdefault("JSBSIM_DEBUG", "0")  # no start-up banner in the table
    fdm = jsbsim.FGFDMExec(str(root))
    fdm.set_debug_level(0)
    fdm.load_model("freya")
    fdm["ic/h-sl-ft"], fdm["ic/vt-fps"], fdm["ic/alpha-rad"] = 500.0, 13.59 / 0.3048, 0.065
    fdm.run_ic()
    n = 20_000
    start = time.perf_counter()
    for _ in range(n):
        fdm.run()
    return row("JSBSim time step (freya)", f"{(time.perf_counter() - start) / n * 1e9:.0f}", "ns/step",
               note="whole step: aero, EOM, atmosphere")


def memory_row(files: list[Path]) -> tuple[str, ...]:
    largest = max(files, key=lambda p: p.stat().st_size)
    code = ("import resource, sys, datcomkit\n"
            "from datcomkit.targets import TARGETS, EmitError\n"
            "out = datcomkit.read_out(sys.argv[1])\n"
            "try:\n    m = datcomkit.compile(out)\n"
            "    for t in TARGETS:\n"
            "        try: datcomkit.emit(m, t)\n"
            "        except EmitError: pass\n"
            "except datcomkit.DatcomError: pass\n"
            # VmHWM: the peak of this program's own memory.  ru_maxrss would not do: Linux keeps it across
            # exec, so a child forked from this (large, after the sweeps) process starts at its size.
            "try:\n    print(next(int(line.split()[1]) for line in open('/proc/self/status')\n"
            "                     if line.startswith('VmHWM:')))\n"
            "except OSError:\n    print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)\n")
    kib = int(subprocess.run([sys.executable, "-c", code, str(largest)], capture_output=True, text=True,
                             check=True).stdout)
    return row("peak RSS, largest output", f"{kib / 1024:.0f}", "MiB",
               note=f"{largest.name}, {largest.stat().st_size / 1e6:.2f} MB: read, compile, emit all")


SWEEP = {"SYNTHS.XCG": "0.15:0.21:10", "WGPLNF.TWISTA": "-4.5:0:10"}  # Freya, 100 points
DATCOM_BUILD = REPO.parent / "shared" / "datcom" / "build.sh"


def datcom_for_bench(scratch: Path) -> tuple[Path | None, str]:
    """The DATCOM executable of the sweep rows: $DATCOMKIT_DATCOM, else built from ../shared into ``scratch``
    (None, and why, when neither can be had)."""
    if os.environ.get("DATCOMKIT_DATCOM"):
        return Path(os.environ["DATCOMKIT_DATCOM"]), "$DATCOMKIT_DATCOM"
    if not DATCOM_BUILD.is_file() or shutil.which("gfortran") is None:
        return None, "no DATCOM: set DATCOMKIT_DATCOM, or have ../shared/datcom and gfortran"
    executable = scratch / "datcom" / "datcom"
    executable.parent.mkdir()
    built = subprocess.run(["bash", str(DATCOM_BUILD), str(executable)], capture_output=True, text=True)
    return (executable, "built from ../shared") if built.returncode == 0 else (None, "the DATCOM build failed")


def bare_loop(executable: Path, texts: list[str], scratch: Path) -> float:
    """Seconds of DATCOM alone over ``texts``: per card a fresh folder, the card written, DATCOM run (waited
    for without a timeout) and its output.dat read, in a plain loop."""
    start = time.perf_counter()
    for text in texts:
        with tempfile.TemporaryDirectory(dir=scratch) as folder:
            Path(folder, "card.dcm").write_text(text, encoding="latin-1")
            subprocess.run([str(executable), "card.dcm"], cwd=folder, stdin=subprocess.DEVNULL,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
            Path(folder, "output.dat").read_bytes()
    return time.perf_counter() - start


def sweep_rows(scratch: Path, repeat: int) -> list[tuple[str, ...]]:
    """Sweep points per second at --jobs 1 and 2 (run_sweep with a fresh cache each time, as the command runs
    it) against DATCOM alone in a plain loop over the same cards; the median of ``repeat`` turns each.

    The ratios are paired: each is taken within a turn, between runs next to each other (the loop, then --jobs 1,
    then --jobs 2, then two loops at once), and the median of the turns' ratios is the verdict's, its range in
    the note; the machine's speed drifts between turns by more than the targets' margins."""
    import itertools

    from datcomkit.sweep_run import run_sweep
    from datcomkit.sweep_spec import card_at, from_api, resolve

    executable, where = datcom_for_bench(scratch)
    if executable is None:
        return [row("sweep points/s", "-", "pts/s", note=where)]
    card = datcomkit.read_card(REPO / "samples" / "freya.dcm")
    varies = resolve([from_api(key, values) for key, values in SWEEP.items()], card)
    texts = [datcomkit.write_card(card_at(card, varies, values))
             for values in itertools.product(*(v.values for v in varies))]
    n = len(texts)
    times: dict[str, list[float]] = {"bare": [], "1": [], "2": [], "bare2": []}  # a turn's order
    cpu: dict[str, list[tuple[float, float]]] = {"bare": [], "1": []}  # (this process's, its children's) s
    run_sweep(card, SWEEP, datcom=executable, jobs=2)  # untimed: imports xarray, fills the page cache
    gc.freeze()  # as `datcomkit sweep` freezes what its imports made before it runs the sweep
    try:
        for turn in range(repeat):  # the four take turns: they see the same machine
            for name in times:
                before, start = os.times(), time.perf_counter()
                if name == "bare":
                    bare_loop(executable, texts, scratch)
                elif name == "bare2":  # what two CPUs give DATCOM alone here: the ceiling of --jobs 2 / --jobs 1
                    with ThreadPoolExecutor(2) as loops:
                        list(loops.map(lambda half: bare_loop(executable, half, scratch), (texts[0::2], texts[1::2])))
                else:
                    run_sweep(card, SWEEP, datcom=executable, jobs=int(name), cache=scratch / f"sweep-{turn}-{name}")
                times[name].append(time.perf_counter() - start)
                after = os.times()
                if name in cpu:
                    cpu[name].append((after.user + after.system - before.user - before.system,
                                      after.children_user + after.children_system
                                      - before.children_user - before.children_system))
    finally:
        gc.unfreeze()
    rate = {name: n / statistics.median(values) for name, values in times.items()}
    paired = {key: [a / b for a, b in zip(times[slow], times[fast])]  # each turn's ratio of rates
              for key, (slow, fast) in {"one": ("bare", "1"), "two": ("1", "2"), "machine": ("bare", "bare2")}.items()}
    one, two, machine = (statistics.median(paired[key]) for key in ("one", "two", "machine"))
    spread = {key: f"{min(values):.2f}-{max(values):.2f}" for key, values in paired.items()}
    own = (1 / rate["1"] - 1 / rate["bare"]) * 1e3
    # CPU time, steadier than wall time on a machine whose speed drifts: the sweep's own (its process's, less the
    # plain loop's own for starting and waiting for DATCOM) against DATCOM's (the children's of the plain loop)
    own_cpu = (statistics.median(c[0] for c in cpu["1"]) - statistics.median(c[0] for c in cpu["bare"])) / n * 1e3
    datcom_cpu = statistics.median(c[1] for c in cpu["bare"]) / n * 1e3
    note = f"Freya XCG x twist, {n} points, median of {repeat}; DATCOM {where}"
    return [row("DATCOM alone, a plain loop", f"{rate['bare']:.0f}", "pts/s", note=note),
            row("DATCOM alone, two loops at once", f"{rate['bare2']:.0f}", "pts/s",
                note=f"{machine:.2f}x the plain loop (turns {spread['machine']}): what two CPUs give DATCOM alone "
                     "on this machine"),
            row("sweep --jobs 1", f"{rate['1']:.0f}", "pts/s", ">= 0.5x", f"{'ok' if one >= 0.5 else 'MISSED'}, "
                f"{one:.2f}x the loop (turns {spread['one']}): datcomkit's own work {own:.1f} ms/point against "
                f"DATCOM's {1e3 / rate['bare']:.1f} ms (CPU: {own_cpu:.1f} against {datcom_cpu:.1f} ms)"),
            row("sweep --jobs 2", f"{rate['2']:.0f}", "pts/s", ">= 1.7x", f"{'ok' if two >= 1.7 else 'MISSED'}, "
                f"{two:.2f}x --jobs 1 (turns {spread['two']}), {two / machine:.2f} of DATCOM alone's {machine:.2f}x "
                "on two loops")]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corpus", type=Path, default=REPO.parent / "shared" / "corpus")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="skip the corpus conversions")
    args = parser.parse_args()
    files = outputs(args.corpus) if args.corpus.is_dir() else []
    if not files:
        files = [FREYA, REPO / "samples" / "ux6.out"]
        print(f"(no corpus at {args.corpus}: parse and memory figures use the bundled samples)")
    rows = []
    with tempfile.TemporaryDirectory() as temporary:
        scratch = Path(temporary)
        rows += parse_rows(files, max(args.repeat, 5))
        rows += cold_rows(max(args.repeat, 5), scratch)
        if not args.quick and args.corpus.is_dir():
            rows += corpus_rows(args.corpus, scratch)
        rows += evaluation_rows(scratch)
        rows += sweep_rows(scratch, args.repeat)
        rows.append(memory_row(files))
    print(f"datcomkit {datcomkit.__version__}, Python {sys.version.split()[0]}, {os.cpu_count()} CPU(s)")
    print(f"| {'figure':<38} | {'value':>9} | {'unit':<7} | {'target':<8} | note")
    print(f"|{'-' * 40}|{'-' * 11}|{'-' * 9}|{'-' * 10}|------")
    for name, value, unit, target, note in rows:
        print(f"| {name:<38} | {value:>9} | {unit:<7} | {target:<8} | {note}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

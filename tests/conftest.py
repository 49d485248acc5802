"""Shared paths and helpers of the test suite."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest
from hypothesis import settings

# The property tests draw from a seed fixed per test (derandomize), so the test command passes or
# fails the same way on every machine.  DATCOMKIT_EXPLORE=1 draws new examples on every run: how to
# hunt for bugs (the fuzz tests have found several), with more examples via HYPOTHESIS settings.
settings.register_profile("fixed", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile("explore" if os.environ.get("DATCOMKIT_EXPLORE") else "fixed")

REPO = Path(__file__).resolve().parents[1]
SAMPLES = REPO / "samples"
CORPUS = REPO.parent / "shared" / "corpus"
CARD_NAME = re.compile(r"\.(dcm|inp|INP|in)$|^for005\.dat$")

needs_corpus = pytest.mark.skipif(
    not CORPUS.is_dir(),
    reason=f"the DATCOM corpus ({CORPUS}) is not beside this clone: it is shared project data, "
           "not shipped with the repository",
)


def corpus_cards() -> list[Path]:
    """Every DATCOM input card of the corpus, ours and published/ (empty without the corpus)."""
    if not CORPUS.is_dir():
        return []
    return sorted(p for p in CORPUS.rglob("*") if p.is_file() and CARD_NAME.search(p.name))


def corpus_id(path: Path) -> str:
    return str(path.relative_to(CORPUS))


def assert_as_validated(model) -> None:
    """``model`` is, type by type and value by value, what pydantic's validation makes of its fields.

    The output reader builds its table columns without validation (``Frozen.trusted``);
    this re-validates a whole output from its own dump and compares the two trees.
    """
    _assert_same(model, type(model).model_validate(model.model_dump()), type(model).__name__)


def assert_groups_as_validated(card) -> None:
    """Every namelist group of ``card`` (and of its effective cases) is what validation makes of its values.

    The card reader builds the groups unvalidated (``Frozen.trusted``) after checking each value's
    kind, size and limit itself.
    """
    for number, case in enumerate(card.cases, 1):
        for group in case.namelists:
            _assert_same(group, type(group)(**group.__dict__), f"case {number} ${group.name}")
    for number, case in enumerate(card.effective(), 1):
        for group in case.namelists.values():
            _assert_same(group, type(group)(**group.__dict__), f"effective case {number} ${group.name}")


def _assert_same(built, validated, where: str) -> None:
    from pydantic import BaseModel

    assert type(built) is type(validated), \
        f"{where}: a {type(built).__name__} where validation makes a {type(validated).__name__}"
    if isinstance(built, BaseModel):
        assert list(built.__dict__) == list(validated.__dict__), f"{where}: fields {list(built.__dict__)}"
        for name, value in built.__dict__.items():
            _assert_same(value, validated.__dict__[name], f"{where}.{name}")
    elif isinstance(built, (tuple, list)):
        assert len(built) == len(validated), f"{where}: {len(built)} items, validated {len(validated)}"
        for i, (a, b) in enumerate(zip(built, validated)):
            _assert_same(a, b, f"{where}[{i}]")
    elif isinstance(built, dict):
        assert list(built) == list(validated), f"{where}: keys {list(built)}"
        for key, value in built.items():
            _assert_same(value, validated[key], f"{where}[{key!r}]")
    elif isinstance(built, float):
        assert built == validated or (built != built and validated != validated), f"{where}: {built} {validated}"
    else:
        assert built == validated, f"{where}: {built!r}, validated {validated!r}"


def flight_states(n: int, seed: int, *, alpha=(-0.3, 0.4), speed=(5.0, 40.0), mach: float = 0.04):
    """``n`` random (State, Controls, rho) about a small aircraft's flight: every rate and control non-zero."""
    import numpy as np

    from datcomkit.aero import Controls, State

    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield (State(alpha=rng.uniform(*alpha), beta=rng.uniform(-0.3, 0.3), p=rng.uniform(-2, 2),
                     q=rng.uniform(-2, 2), r=rng.uniform(-2, 2), V=rng.uniform(*speed), mach=mach,
                     alpha_dot=rng.uniform(-1, 1)),
               Controls(delta_e=rng.uniform(-0.2, 0.2), delta_a=rng.uniform(-0.2, 0.2),
                        delta_r=rng.uniform(-0.3, 0.3)), rng.uniform(0.9, 1.3))


DATCOM_BUILD = REPO.parent / "shared" / "datcom" / "build.sh"


@pytest.fixture(scope="session")
def datcom_executable(tmp_path_factory) -> Path:
    """The real DATCOM (public rev. Jan 96 source), built once per test run from ../shared/datcom/build.sh.

    Skips where ../shared or gfortran is missing (a user's fresh clone has neither); a build that
    fails where both are there fails the tests that need it.
    """
    import shutil
    import subprocess

    if not DATCOM_BUILD.is_file():
        pytest.skip(f"{DATCOM_BUILD} is not beside this clone: the DATCOM source is shared project data, not "
                    "shipped with the repository")
    if shutil.which("gfortran") is None:
        pytest.skip("gfortran is not installed (Debian: apt-get install gfortran; .ci/run installs it): the real "
                    "DATCOM cannot be built")
    executable = tmp_path_factory.mktemp("datcom") / "datcom"
    built = subprocess.run(["bash", str(DATCOM_BUILD), str(executable)], capture_output=True, text=True, timeout=600)
    assert built.returncode == 0 and executable.is_file(), f"{DATCOM_BUILD} failed:\n{built.stderr[-3000:]}"
    return executable

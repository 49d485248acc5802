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

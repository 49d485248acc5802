"""Pages read once, for reading many outputs of one card's variations (a sweep's points).

The outputs of a card with a value changed print most pages again as they were: the section and
wing pages a change of the CG leaves alone, the cases a change of one surface does not touch (over
Freya's 10 x 10 XCG x twist sweep, 8 of the 17 pages of its output are byte for byte the same at every
point, one has 10 versions and one 20: the memo hands back 464 of the 1,000 result pages read).  A
:class:`PageMemo` given to :func:`~datcomkit.output.reads_out` keeps each page it
reads by what decides it: the page's text, the line it starts on, its case's number and the state
the reader carries into the page from the cards echoed before it (the case's alpha schedule, its
$SYMFLP / $ASYFLP deflections, and the file's last line, which a table shorter than its schedule
is checked against).  A page with all of those equal is read the same (``tests/test_output_memo.py``
reads every corpus output and every point of a sweep with a memo and without, and compares them), so
the memo hands back the page read before, with the diagnostics it gave, named after the new file.
The reader's per-file caches (:attr:`~datcomkit.output.reader.OutputBuilder.CACHES`: what it decoded
from a text, by that text, such as a table's block of rows or a flight condition's line) are kept in the
memo too, from one file to the next: a page that changed often holds tables another point printed the
same (Freya's sweep: 369 of the 701 tables of the pages read again).  And a file whose landmarks lex to
the token types of one read before gets that file's parse tree shape with its own tokens, unparsed.

The memo is the caller's, never the module's: a worker reading a sweep's points keeps one, and a
reader without one reads as it always has.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Hashable

from ..errors import Diagnostic
from .model import Page

# Pages kept: a sweep's worker meets each of a point's ~10-20 pages once per point; the ones that
# repeat come back within a few dozen points (a variable swept inside another: every tenth point).
# 512 of Freya's pages, with their keys' texts, hold 7 MiB.
PAGES = 512
# Entries a shared cache may hold before it starts again empty.  A sweep's points keep adding the texts that
# changed: Freya's ~2 blocks of rows and ~4 tables' cells a point, ~20 kB (its 100 points: 9.3 MiB in all with
# the 512 pages); a text comes back within a few dozen points, so 2,000 entries keep hundreds of points' worth.
CACHE_ENTRIES = 2_000


class PageMemo:
    """The last :data:`PAGES` pages read (least recently used out first), by their key.

    One reader at a time: a memo is not shared between threads (each of a Dask worker's has its own).
    """

    def __init__(self, size: int = PAGES) -> None:
        self.size = size
        self._pages: OrderedDict[Hashable, tuple[Page, tuple[Diagnostic, ...]]] = OrderedDict()
        self._caches: dict[str, dict] = {}
        self.hits = 0
        self.misses = 0

    def cache(self, name: str) -> dict:
        """The cache ``name`` shared by the files read with this memo: the reader's (its ``CACHES``, its parse
        trees' shapes) or a caller's of what it makes of the pages (a sweep point's cells of a table); emptied
        when it holds more than :data:`CACHE_ENTRIES`."""
        found = self._caches.setdefault(name, {})
        if len(found) > CACHE_ENTRIES:
            found.clear()
        return found

    def get(self, key: Hashable) -> tuple[Page, tuple[Diagnostic, ...]] | None:
        """The page read under ``key`` and the diagnostics it gave, or None."""
        found = self._pages.get(key)
        if found is None:
            self.misses += 1
            return None
        self.hits += 1
        self._pages.move_to_end(key)
        return found

    def put(self, key: Hashable, page: Page, diagnostics: tuple[Diagnostic, ...]) -> None:
        self._pages[key] = (page, diagnostics)
        if len(self._pages) > self.size:
            self._pages.popitem(last=False)

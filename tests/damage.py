"""Damaged copies of a file's lines for the fuzz tests: lines deleted, repeated, garbled, cut or swapped."""

from __future__ import annotations

from collections.abc import Sequence

from hypothesis import strategies as st


def damage(draw, lines: Sequence[str], *, edits: int, garble_size: int,
           characters: Sequence[str] | None = None) -> str:
    """``lines`` with 1 to ``edits`` damages, joined by newlines.

    A damage deletes, repeats or swaps a line, replaces it by up to ``garble_size``
    Latin-1 characters, cuts the file there, or (with ``characters``) replaces one
    character of it by one of ``characters``.
    """
    lines = list(lines)
    actions = ["delete", "duplicate", "garble", "cut", "swap"] + (["character"] if characters else [])
    for _ in range(draw(st.integers(1, edits))):
        if len(lines) < 2:
            break
        action = draw(st.sampled_from(actions))
        i = draw(st.integers(0, len(lines) - 1))
        if action == "delete":
            del lines[i]
        elif action == "duplicate":
            lines.insert(i, lines[i])
        elif action == "garble":
            lines[i] = draw(st.text(alphabet=st.characters(max_codepoint=255), max_size=garble_size))
        elif action == "cut":
            lines = lines[: max(i, 1)]
        elif action == "character":
            k = draw(st.integers(0, max(len(lines[i]) - 1, 0)))
            lines[i] = lines[i][:k] + draw(st.sampled_from(list(characters))) + lines[i][k + 1:]
        else:
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
    return "\n".join(lines)

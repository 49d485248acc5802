"""The build-up, written once: which term of the model multiplies which state, rate or control.

Every target (the reference :class:`~datcomkit.aero.model.AeroModel`, the Python, C and JSBSim
templates) is generated from :data:`BUILD_UP`, so none can drift from the others.  Each of the six
coefficients is a sum of terms (seeds 002 Eq. 17-22 and 004 Eq. 3.12)::

    CL = CL(a, M)              + CLq q^ + CLad ad^ + dCL(de, M) + dCL(df, M)
       | CL0(M) + CLa(M) a                          | CLde de    | CLdf df
    CD = CD(a, M)              + CDq q^            + dCD(a, de) + dCD(a, df)
       | CD0 + CDa a                                | CDde de    | CDdf df
    Cm = Cm(a, M)              + Cmq q^ + Cmad ad^ + dCm(de, M) + dCm(df, M)
       | Cm0 + Cma a                                | Cmde de    | Cmdf df
    CY = CYb b + CYp p^ + CYr r^ + CYda da + CYdr dr
    Cl = Clb b + Clp p^ + Clr r^ + dCl(da)    | Clda da      + Cldr dr
    Cn = Cnb b + Cnp p^ + Cnr r^ + dCn(a, da) | Cnda da      + Cndr dr

with q^ = q c/2V, ad^ = alpha-dot c/2V, p^ = p b/2V, r^ = r b/2V; de the elevator, df the
flap, da the ailerons, dr the rudder.  ``|`` separates the forms a
contribution (a *slot*) can take: DATCOM's table, or the linear form of given coefficients.  A
model uses, per slot, the first form it has a term of; a slot with no term is left out (the
model lists it as missing).  Every term is a lookup over alpha, Mach and, for an increment table,
the deflection of its control, held at its edge values outside its breakpoints.

**Rates without a division by V.**  A rate term enters the forces as
qbar S (term q^) = 1/4 rho V S (term q c): the targets sum, per coefficient, the *static* part
``st`` (terms times 1, alpha, beta or a deflection) and the *rate* part ``rt`` (terms times
rate x length, in m rad/s) and form::

    coefficient = st + rt / (2V)   (for V > 0; st at V = 0: the non-dimensional rates are 0 at rest)
    force       = qbar S st + (rho V S / 4) rt      (finite at every V, 0 at V = 0)

in this order of operations, summed term by term in :data:`BUILD_UP` order, so that the Python
and C targets repeat the reference to the last bit.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable
from dataclasses import dataclass

COEFFICIENTS = ("CL", "CD", "Cm", "CY", "Cl", "Cn")
STATE = ("alpha", "beta", "p", "q", "r", "V", "mach", "alpha_dot")  # rad, rad/s, m/s, -
CONTROLS = ("delta_e", "delta_a", "delta_r", "delta_f")  # rad
RATE_LENGTH = {"q": "cbar", "alpha_dot": "cbar", "p": "b", "r": "b"}  # each rate's reference length
FACTORS = ("alpha", "beta", *CONTROLS)  # what a static term may be multiplied by
CONTROL_NAMES = {"delta_e": "elevator (DATCOM's symmetric device, trailing edge down positive)",
                 "delta_a": "aileron, delta_a = (DELTAL - DELTAR)/2",
                 "delta_r": "rudder, in the sign convention of the given CYdr, Cldr, Cndr",
                 "delta_f": "flap (DATCOM's high-lift device, trailing edge down positive)"}
DELTA_SUFFIXES = {"_de": "delta_e", "_da": "delta_a", "_dr": "delta_r", "_df": "delta_f"}  # of table names


@dataclass(frozen=True)
class Term:
    """One term of the build-up (names from :mod:`datcomkit.vocabulary`).

    ``slot``/``form``: the contribution the term belongs to and which of its forms (0 DATCOM's
    table, 1 the linear form); ``factor``: the state or control the term is multiplied by;
    ``rate``: the body rate it is multiplied by (with the rate's length, over 2V); ``delta``:
    the control on the delta axis of its lookup.
    """

    name: str
    coefficient: str
    slot: str
    form: int = 0
    factor: str | None = None
    rate: str | None = None
    delta: str | None = None

    @property
    def length(self) -> str | None:
        """``cbar`` or ``b`` for a rate term, else None."""
        return RATE_LENGTH[self.rate] if self.rate else None


def _terms() -> tuple[Term, ...]:
    terms = []
    for c, elevator in (("CL", True), ("CD", True), ("Cm", True)):
        terms += [Term(c, c, f"{c}(alpha)"), Term(f"{c}0", c, f"{c}(alpha)", 1),
                  Term(f"{c}a", c, f"{c}(alpha)", 1, factor="alpha")]
        terms.append(Term(f"{c}q", c, f"{c}q", rate="q"))
        if c != "CD":
            terms.append(Term(f"{c}ad", c, f"{c}ad", rate="alpha_dot"))
        if elevator:
            terms += [Term(f"d{c}_de", c, f"{c}(delta_e)", delta="delta_e"),
                      Term(f"{c}de", c, f"{c}(delta_e)", 1, factor="delta_e"),
                      Term(f"d{c}_df", c, f"{c}(delta_f)", delta="delta_f"),
                      Term(f"{c}df", c, f"{c}(delta_f)", 1, factor="delta_f")]
    for c in ("CY", "Cl", "Cn"):
        terms += [Term(f"{c}b", c, f"{c}b", factor="beta"), Term(f"{c}p", c, f"{c}p", rate="p"),
                  Term(f"{c}r", c, f"{c}r", rate="r")]
        if c == "CY":
            terms.append(Term("CYda", c, "CY(delta_a)", factor="delta_a"))
        else:
            terms += [Term(f"d{c}_da", c, f"{c}(delta_a)", delta="delta_a"),
                      Term(f"{c}da", c, f"{c}(delta_a)", 1, factor="delta_a")]
        terms.append(Term(f"{c}dr", c, f"{c}(delta_r)", factor="delta_r"))
    return tuple(terms)


BUILD_UP: tuple[Term, ...] = _terms()
BY_NAME: dict[str, Term] = {term.name: term for term in BUILD_UP}
SLOTS: tuple[str, ...] = tuple(dict.fromkeys(term.slot for term in BUILD_UP))


def delta_control(name: str) -> str | None:
    """The control on the delta axis of the table ``name`` (any table of the vocabulary: build-up or not)."""
    term = BY_NAME.get(name)
    if term is not None:
        return term.delta
    return next((control for suffix, control in DELTA_SUFFIXES.items() if name.endswith(suffix)), None)


def active(present: Iterable[str]) -> tuple[Term, ...]:
    """The terms of the build-up a model with the terms ``present`` evaluates, in build-up order.

    Per slot the first form with a term present; the other forms' terms (DATCOM's printed CLa
    beside its CL table, say) stay in the model for the linear models but are not summed.
    """
    return _active(frozenset(present))


@functools.lru_cache(maxsize=256)
def _active(have: frozenset[str]) -> tuple[Term, ...]:
    # Cached: a model's coefficients are evaluated hundreds of times (its trim, Jacobian and
    # emitted tables), each asking for its build-up, which depends on the names alone.
    chosen: dict[str, int] = {}
    for term in BUILD_UP:
        if term.name in have and term.slot not in chosen:
            chosen[term.slot] = term.form
    return tuple(term for term in BUILD_UP if term.name in have and chosen.get(term.slot) == term.form)


def missing(present: Iterable[str]) -> tuple[str, ...]:
    """The build-up terms a model with ``present`` lacks: every term of an empty slot's first form,
    and the absent terms of the form a slot uses."""
    have = set(present)
    used = {term.slot: term.form for term in active(have)}
    return tuple(term.name for term in BUILD_UP
                 if term.name not in have and term.form == used.get(term.slot, 0))


def parts(terms: Iterable[Term]) -> dict[str, tuple[list[Term], list[Term]]]:
    """Per coefficient, its (static terms, rate terms) in build-up order."""
    out: dict[str, tuple[list[Term], list[Term]]] = {c: ([], []) for c in COEFFICIENTS}
    for term in terms:
        out[term.coefficient][1 if term.rate else 0].append(term)
    return out

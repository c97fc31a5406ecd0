"""Requirements as data: certification and handling-qualities criteria on the modes of a linear model.

A *criteria file* (TOML) holds requirements, one ``[[requirement]]`` table each, with its citation (document,
paragraph, edition), the quality of the reading (``primary``: read from the document itself; ``secondary``: from
another source, cited), where it applies (flight regime, speed range, mode kind, period range, mode names, axis),
and either a limit on one quantity of a mode (``quantity``, ``relation``, ``limit``, ``unit``) or a levels chart
(Level 1/2 boundaries as polylines in the ``zeta-wn`` or ``sigma-wd`` plane, with the reading's accuracy). A
requirement whose number could not be read from the document is shipped without it (``limit_status = "not read"``
and the reason): it is listed, never evaluated, and never given an invented boundary.

:func:`evaluate` holds every requirement against a :class:`analysis.numerics.modes.ModeTable` and returns a
:class:`Compliance` table: one row per requirement and applicable mode, with the value, the relation, the limit,
the margin (positive: met with that much to spare, in the unit of the limit), the verdict (:data:`VERDICTS`) and
the Level for a levels chart. A requirement that is not met is a finding about the aircraft, not a failed check of
the report; only a requirement declared ``required`` for the model turns a ``does not meet`` into a CI failure.

The Part 60 tolerances (:data:`PART60_TOLERANCES`, 14 CFR Part 60 Appendix C Table C2A) compare a model's modes
with flight-test values as a simulator qualification would (:func:`part60_tolerance`).

Criteria files are user input: every malformed field raises :class:`analysis.io.DataError` naming the file and
the field.

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook, Sect. 3.3: the state
   vector of eq. (3.8), whose states name the axes of a requirement.
.. [2] 14 CFR Part 60, Appendix C, Table C2A (helicopter FFS objective tests), items 2.c.3.a and 2.d.3.a.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np

from analysis.base.checks import ID_WORD
from analysis.base.config import HOVER_SPEED
from analysis.io import DATA_DIR, DataError, finite_number, load_toml
from analysis.base.tolerances import PART60_TOLERANCES
from analysis.base.units import FT, KNOT, SPEED_UNITS

__all__ = ["QUANTITIES", "SYMBOLS", "RELATIONS", "VERDICTS", "PLANES", "AXES", "FLIGHTS", "MODE_KINDS", "SPEED_UNITS",
           "SHIPPED_DIR", "MARGIN_RTOL", "MARGIN_ATOL", "PART60_TOLERANCES", "Boundary", "Requirement",
           "RequirementRow", "Compliance", "parse_criteria", "load_criteria", "shipped_criteria", "mode_quantity",
           "evaluate", "part60_tolerance", "level_of", "row_id", "REQUIRE_ENV", "CRITERIA_ENV",
           "required_of", "assert_claims", "evaluate_review", "main"]

#: Quantities a requirement may limit: name -> (unit, meaning).
QUANTITIES = {
    "damping": ("-", "damping ratio ζ = −Re(λ)/|λ|"),
    "frequency": ("rad/s", "natural frequency ω_n = |λ|"),
    "damped_frequency": ("rad/s", "damped frequency ω_d = |Im(λ)|"),
    "sigma": ("1/s", "σ = −Re(λ) (positive: damped)"),
    "zeta_wn": ("1/s", "ζ ω_n = −Re(λ)"),
    "period": ("s", "damped period 2π/ω_d"),
    "time_to_half": ("s", "time to half amplitude ln 2/σ (∞ when the mode does not decay)"),
    "time_to_double": ("s", "time to double amplitude ln 2/(−σ) (∞ when the mode does not grow)"),
    "time_constant": ("s", "time constant −1/Re(λ) of a real mode (negative when it diverges)"),
}
#: Symbols of the quantities, for tables and charts.
SYMBOLS = {"damping": "ζ", "frequency": "ω_n", "damped_frequency": "ω_d", "sigma": "σ", "zeta_wn": "ζω_n",
           "period": "T", "time_to_half": "t_½", "time_to_double": "t_2", "time_constant": "τ"}
#: Relations between a value and its limit.
RELATIONS = ("<", "<=", ">", ">=")
#: Verdicts of a requirement row, in the order the report lists them.
VERDICTS = ("meets", "does not meet", "not applicable", "not evaluated")
#: Planes of a levels chart: name -> (x quantity, y quantity); a mode is in Level n when it lies on or above the
#: Level-n boundary (y >= boundary(x)).
PLANES = {"zeta-wn": ("frequency", "damping"), "sigma-wd": ("damped_frequency", "sigma")}
#: Axes a requirement may name: the rigid-body states of eq. (3.8) that carry a mode of that axis.
AXES = {"longitudinal": ("u", "w", "q", "theta"), "lateral-directional": ("v", "p", "r", "phi"),
        "pitch": ("q", "theta"), "roll": ("p", "phi"), "yaw": ("r",), "heave": ("w",)}
#: A mode belongs to an axis when its axis states carry at least this share of its rigid-body participation [-]
#: (more than half: the axis carries the mode more than all other states together).
AXIS_SHARE = 0.5
FLIGHTS = ("hover", "forward", "any")
MODE_KINDS = ("oscillatory", "aperiodic", "any")
#: The shipped criteria files.
SHIPPED_DIR = DATA_DIR / "criteria"
#: A requirement row's margin may move by ``MARGIN_RTOL |accepted| + MARGIN_ATOL`` [unit of the limit] before
#: ``make regress`` reports it (the movement a property check's value is allowed).
MARGIN_RTOL = 1e-6
MARGIN_ATOL = 1e-9



def part60_tolerance(name: str, kind: str, published: float) -> tuple[float, str]:
    """Absolute tolerance of a published mode value under a Part 60 Table C2A tolerance kind.

    Parameters
    ----------
    name : str
        ``"part60.long_term"`` or ``"part60.lateral_directional"``.
    kind : str
        Published quantity: ``period`` [s], ``time_constant`` [s] (time to half or double amplitude is ln 2 times
        it, so ±10 % of one is ±10 % of the other), ``time_to_half`` [s] or ``damping`` [-].
    published : float
        The published (flight-test) value, in its unit.

    Returns
    -------
    atol : float
        The allowed difference [unit of the value]: ``max(rtol |published|, atol)`` (the table's "or").
    text : str
        The tolerance in words, with the table item.

    Raises
    ------
    KeyError
        For an unknown tolerance kind or a quantity the table item does not cover.
    """
    spec = PART60_TOLERANCES[name]
    if kind not in spec:
        raise KeyError(f"{name} has no tolerance for {kind!r}; it covers "
                       f"{[k for k in spec if k != 'item']}")
    rtol, atol = spec[kind]
    parts = ([f"±{rtol:.0%}"] if rtol else []) + ([f"±{atol:g}"] if atol else [])
    return max(rtol * abs(published), atol), f"{' or '.join(parts)} ({spec['item']})"


# --------------------------------------------------------------------------------------------- the format
@dataclass(frozen=True)
class Boundary:
    """A boundary of a levels chart: a mode on or above the polyline (y >= y(x)) is at least in ``level``.

    Attributes
    ----------
    level : int
        1 (the Level 1/2 boundary) or 2 (the Level 2/3 boundary).
    x, y : tuple of float
        The digitised polyline, x increasing [units of the plane's quantities]; outside its x range the boundary
        is not defined (the mode is not assessed against it).
    """

    level: int
    x: tuple
    y: tuple

    def at(self, xv: float) -> float:
        """The boundary's y at ``xv`` (linear between the points; nan outside the digitised range).

        Parameters
        ----------
        xv : float
            The x quantity of the plane [its unit, :data:`QUANTITIES`].

        Returns
        -------
        float
            The boundary's y [unit of the y quantity], nan outside ``[x[0], x[-1]]``.
        """
        if not (self.x[0] <= xv <= self.x[-1]):
            return float("nan")
        return float(np.interp(xv, self.x, self.y))


@dataclass(frozen=True)
class Requirement:
    """One requirement of a criteria file (see the module docstring and the README for the format).

    Attributes
    ----------
    id, title : str
        Identifier (a word of letters, digits and ``_ . + -``) and title.
    document, paragraph, edition : str
        The citation: document, paragraph (figure or table) and edition.
    source_quality : {"primary", "secondary"}
        Read from the document itself, or from another source (``secondary_source``).
    file : str
        The criteria file it was read from.
    text, secondary_source, read_from, reading : str
        The requirement's words, the secondary source, what was read, and how it was read.
    flight : {"hover", "forward", "any"}
        Flight regime it applies to.
    speed_range : tuple of float or None
        ``(min, max)`` airspeed [m/s] it applies to; either may be nan (open).
    speed_text : str
        The speed range in the file's unit, in words.
    mode_kind : {"oscillatory", "aperiodic", "any"}
        Kind of mode it applies to.
    period_range : tuple of float or None
        ``(min, max)`` period [s] of the oscillatory modes it applies to, min inclusive, max exclusive (nan: open).
    modes, exclude_modes : tuple of str
        Mode names it applies to (all when empty), and names it excludes.
    axis : str
        An axis of :data:`AXES`, or ``""``.
    quantity, relation : str
        The limited quantity (:data:`QUANTITIES`; for a chart its y quantity) and the relation (:data:`RELATIONS`).
    limit : float or None
        The limit [unit]; None for a chart or a limit not read.
    unit : str
        Unit of the quantity.
    plane : str
        A plane of :data:`PLANES` for a levels chart, else ``""``.
    boundaries : tuple of Boundary
        The chart's boundaries, Level 1 first.
    accuracy : float or None
        Accuracy of the reading [unit of the y quantity or of the limit].
    limit_status : {"given", "not read"}
        Whether the number was read from the document.
    not_read : str
        Why it was not read.
    assumptions : tuple of str
        Assumptions of the reading, in words.
    """

    id: str
    title: str
    document: str
    paragraph: str
    edition: str
    source_quality: str
    file: str
    text: str = ""
    secondary_source: str = ""
    read_from: str = ""
    reading: str = ""
    flight: str = "any"
    speed_range: tuple | None = None          # (min, max) [m/s]; either may be nan (open)
    speed_text: str = ""
    mode_kind: str = "any"
    period_range: tuple | None = None         # (min, max) [s], min inclusive, max exclusive
    modes: tuple = ()
    exclude_modes: tuple = ()
    axis: str = ""
    quantity: str = ""
    relation: str = ""
    limit: float | None = None
    unit: str = ""
    plane: str = ""
    boundaries: tuple = ()
    accuracy: float | None = None
    limit_status: str = "given"
    not_read: str = ""
    assumptions: tuple = ()

    @property
    def citation(self) -> str:
        """Document, paragraph (figure or table) and edition."""
        return f"{self.document}, {self.paragraph} ({self.edition})"

    @property
    def is_chart(self) -> bool:
        return bool(self.plane)

    def applies_to(self) -> str:
        """Where the requirement applies, in words.

        Returns
        -------
        str
            Flight regime, speed range, mode kind (with the period range), mode names, exclusions and axis,
            joined by ``"; "``.
        """
        parts = [{"any": "any flight condition", "hover": "hover and low speed", "forward": "forward flight"}[
            self.flight]]
        if self.speed_text:
            parts.append(self.speed_text)
        kind = {"any": "every mode", "oscillatory": "oscillatory modes", "aperiodic": "aperiodic (real) modes"}[
            self.mode_kind]
        if self.period_range:
            lo, hi = self.period_range
            kind += (f" with period {'≥ ' + format(lo, 'g') + ' s' if not math.isnan(lo) else ''}"
                     f"{' and ' if not math.isnan(lo) and not math.isnan(hi) else ''}"
                     f"{'< ' + format(hi, 'g') + ' s' if not math.isnan(hi) else ''}")
        parts.append(kind)
        if self.modes:
            parts.append("modes named " + ", ".join(self.modes))
        if self.exclude_modes:
            parts.append("except " + ", ".join(self.exclude_modes))
        if self.axis:
            parts.append(f"{self.axis} axis")
        return "; ".join(parts)

    def limit_text(self) -> str:
        """The limit in words (``>= 20 s``), or why it is not given.

        Returns
        -------
        str
            ``"<symbol> <relation> <limit> <unit>"``, ``"levels chart (<y> vs <x>), <n> boundaries"``, or
            ``"not read: <reason>"``.
        """
        if self.limit_status != "given":
            return "not read: " + self.not_read
        if self.is_chart:
            x, y = PLANES[self.plane]
            return f"levels chart ({y} vs {x}), {len(self.boundaries)} boundaries"
        return f"{SYMBOLS[self.quantity]} {self.relation} {self.limit:g} {self.unit}"


def _err(file, where, msg) -> DataError:
    return DataError(f"{file}: field '{where}' {msg}")


def _s(d, key, file, where, required=True, default=""):
    if key not in d:
        if required:
            raise _err(file, where + key, "is missing")
        return default
    v = d[key]
    if not isinstance(v, str) or (required and not v.strip()):
        raise _err(file, where + key, f"must be a non-empty string, got {v!r}")
    return v


def _num(d, key, file, where, required=True):
    if key not in d:
        if required:
            raise _err(file, where + key, "is missing")
        return None
    v = d[key]
    if not finite_number(v):
        raise _err(file, where + key, f"must be a finite number, got {v!r}")
    return float(v)


def _choice(d, key, file, where, choices, default):
    v = d.get(key, default)
    if v not in choices:
        raise _err(file, where + key, f"must be one of {list(choices)}, got {v!r}")
    return v


def _names(d, key, file, where):
    v = d.get(key, [])
    if not isinstance(v, list) or not all(isinstance(s, str) and s for s in v):
        raise _err(file, where + key, f"must be a list of mode names, got {v!r}")
    return tuple(v)


_KNOWN = {"id", "title", "text", "document", "paragraph", "edition", "source_quality", "secondary_source",
          "read_from", "reading", "flight", "speed_min", "speed_max", "speed_unit", "mode_kind", "period_min",
          "period_max", "period_unit", "modes", "exclude_modes", "axis", "quantity", "relation", "limit", "unit",
          "plane", "boundary", "accuracy", "limit_status", "not_read", "assumptions"}


def _requirement(r, k, top, file) -> Requirement:
    where = f"requirement[{k + 1}]."
    if not isinstance(r, dict):
        raise _err(file, f"requirement[{k + 1}]", "must be a table")
    unknown = sorted(set(r) - _KNOWN)
    if unknown:
        raise _err(file, where + unknown[0], f"is not a requirement field (fields are {sorted(_KNOWN)})")
    rid = _s(r, "id", file, where)
    if not ID_WORD.fullmatch(rid):
        raise _err(file, where + "id", f"must be a word of letters, digits and _ . + -, got {rid!r}")
    where = f"requirement[{k + 1}] ({rid})."
    merged = {**{key: top[key] for key in ("document", "edition", "source_quality", "secondary_source",
                                            "read_from") if key in top}, **r}
    quality = _choice(merged, "source_quality", file, where, ("primary", "secondary"), None)
    secondary = _s(merged, "secondary_source", file, where, required=quality == "secondary")
    flight = _choice(r, "flight", file, where, FLIGHTS, "any")
    speed_range, speed_text = None, ""
    if "speed_min" in r or "speed_max" in r:
        unit = _choice(r, "speed_unit", file, where, tuple(SPEED_UNITS), None)
        lo, hi = _num(r, "speed_min", file, where, False), _num(r, "speed_max", file, where, False)
        if lo is not None and hi is not None and hi < lo:
            raise _err(file, where + "speed_max", f"is below speed_min ({hi} < {lo})")
        speed_range = (lo * SPEED_UNITS[unit] if lo is not None else float("nan"),
                       hi * SPEED_UNITS[unit] if hi is not None else float("nan"))
        speed_text = "speed " + (f"from {lo:g} {unit} " if lo is not None else "") + \
            (f"up to {hi:g} {unit}" if hi is not None else "")
    kind = _choice(r, "mode_kind", file, where, MODE_KINDS, "any")
    period_range = None
    if "period_min" in r or "period_max" in r:
        if kind != "oscillatory":
            raise _err(file, where + "mode_kind", "must be \"oscillatory\" when a period range is given")
        _choice(r, "period_unit", file, where, ("s",), "s")
        lo, hi = _num(r, "period_min", file, where, False), _num(r, "period_max", file, where, False)
        if (lo is not None and lo < 0) or (hi is not None and lo is not None and hi <= lo):
            raise _err(file, where + "period_max", "must exceed period_min >= 0")
        period_range = (lo if lo is not None else float("nan"), hi if hi is not None else float("nan"))
    axis = _choice(r, "axis", file, where, ("",) + tuple(AXES), "")
    status = _choice(r, "limit_status", file, where, ("given", "not read"), "given")
    not_read = _s(r, "not_read", file, where, required=status == "not read")
    assumptions = r.get("assumptions", [])
    if not isinstance(assumptions, list) or not all(isinstance(a, str) and a.strip() for a in assumptions):
        raise _err(file, where + "assumptions", f"must be a list of sentences, got {assumptions!r}")
    quantity = relation = unit = plane = ""
    limit = accuracy = None
    boundaries: list = []
    if status == "given":
        if "plane" in r:
            plane = _choice(r, "plane", file, where, tuple(PLANES), None)
            bl = r.get("boundary")
            if not isinstance(bl, list) or not bl:
                raise _err(file, where + "boundary", "must be an array of tables ([[requirement.boundary]]) with "
                           "level, x and y")
            for j, b in enumerate(bl):
                bw = f"{where}boundary[{j + 1}]."
                if not isinstance(b, dict):
                    raise _err(file, bw[:-1], "must be a table with level, x and y")
                lvl = b.get("level")
                if lvl not in (1, 2) or isinstance(lvl, bool):
                    raise _err(file, bw + "level", f"must be 1 (Level 1/2 boundary) or 2 (Level 2/3), got {lvl!r}")
                xs, ys = b.get("x"), b.get("y")
                for nm, v in (("x", xs), ("y", ys)):
                    if not isinstance(v, list) or len(v) < 2 or any(
                            not finite_number(t) for t in v):
                        raise _err(file, bw + nm, f"must be a list of at least two finite numbers, got {v!r}")
                if len(xs) != len(ys):
                    raise _err(file, bw + "y", f"has {len(ys)} points, x has {len(xs)}")
                if any(b2 <= a2 for a2, b2 in zip(xs, xs[1:])):
                    raise _err(file, bw + "x", "must increase strictly")
                boundaries.append(Boundary(int(lvl), tuple(map(float, xs)), tuple(map(float, ys))))
            if len({b.level for b in boundaries}) != len(boundaries):
                raise _err(file, where + "boundary", "gives a level twice")
            if 1 not in {b.level for b in boundaries}:
                raise _err(file, where + "boundary", "must include the Level 1 boundary (level = 1)")
            accuracy = _num(r, "accuracy", file, where)
            if accuracy < 0:
                raise _err(file, where + "accuracy", "must be >= 0 (the reading's accuracy in the y quantity)")
            quantity = PLANES[plane][1]
            unit = QUANTITIES[quantity][0]
            relation = ">="
        else:
            quantity = _choice(r, "quantity", file, where, tuple(QUANTITIES), None)
            relation = _choice(r, "relation", file, where, RELATIONS, None)
            limit = _num(r, "limit", file, where)
            unit = _s(r, "unit", file, where)
            if unit != QUANTITIES[quantity][0]:
                raise _err(file, where + "unit", f"must be {QUANTITIES[quantity][0]!r} for {quantity}, got {unit!r}")
            accuracy = _num(r, "accuracy", file, where, required=False)
    elif any(key in r for key in ("limit", "boundary", "plane")):
        raise _err(file, where + "limit_status", "is \"not read\" but a limit or boundary is given")
    else:
        quantity = _choice(r, "quantity", file, where, ("",) + tuple(QUANTITIES), "")
        unit = QUANTITIES[quantity][0] if quantity else ""
    return Requirement(
        id=rid, title=_s(r, "title", file, where), document=_s(merged, "document", file, where),
        paragraph=_s(r, "paragraph", file, where), edition=_s(merged, "edition", file, where),
        source_quality=quality, file=str(file), text=_s(r, "text", file, where, required=False),
        secondary_source=secondary, read_from=_s(merged, "read_from", file, where, required=False),
        reading=_s(r, "reading", file, where, required=False), flight=flight, speed_range=speed_range,
        speed_text=speed_text, mode_kind=kind, period_range=period_range, modes=_names(r, "modes", file, where),
        exclude_modes=_names(r, "exclude_modes", file, where), axis=axis, quantity=quantity, relation=relation,
        limit=limit, unit=unit, plane=plane, boundaries=tuple(sorted(boundaries, key=lambda b: b.level)),
        accuracy=accuracy, limit_status=status, not_read=not_read, assumptions=tuple(assumptions))


def parse_criteria(data: dict, file: str | os.PathLike) -> list[Requirement]:
    """Validate a parsed criteria file.

    Parameters
    ----------
    data : dict
        The TOML file's top level: optional defaults ``document``, ``edition``, ``source_quality``,
        ``secondary_source``, ``read_from`` for its requirements, and ``requirement``, an array of tables.
    file : str or path
        The file, named in every error.

    Returns
    -------
    list of Requirement
        In the file's order.

    Raises
    ------
    DataError
        Naming the file and the field.
    """
    file = str(file)
    top = {"title", "document", "edition", "source_quality", "secondary_source", "read_from", "requirement",
           "__file__"}
    unknown = sorted(set(data) - top)
    if unknown:
        raise _err(file, unknown[0], f"is not a criteria file field (fields are {sorted(top - {'__file__'})})")
    lst = data.get("requirement")
    if not isinstance(lst, list) or not lst:
        raise _err(file, "requirement", "must be a non-empty array of tables ([[requirement]])")
    reqs = [_requirement(r, k, data, file) for k, r in enumerate(lst)]
    seen = set()
    for k, r in enumerate(reqs):
        if r.id in seen:
            raise _err(file, f"requirement[{k + 1}].id", f"repeats {r.id!r}")
        seen.add(r.id)
    return reqs


def load_criteria(paths: Sequence[str | os.PathLike] | str | os.PathLike) -> list[Requirement]:
    """Read criteria files (a file, or every ``*.toml`` of a folder, sorted by name), validated.

    Parameters
    ----------
    paths : str, os.PathLike or sequence of them
        Criteria files and folders.

    Returns
    -------
    list of Requirement
        Every requirement, file by file.

    Raises
    ------
    DataError
        On a malformed file (naming the file and the field), or one requirement id in two files.
    """
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    files = []
    for p in paths:
        p = Path(p)
        files += sorted(p.glob("*.toml")) if p.is_dir() else [p]
    out: list[Requirement] = []
    where = {}
    for f in files:
        for r in parse_criteria(load_toml(f), f):
            if r.id in where:
                raise DataError(f"{f}: requirement id {r.id!r} is also defined in {where[r.id]}")
            where[r.id] = f
            out.append(r)
    return out


def shipped_criteria(user: str | os.PathLike | None = None) -> list[Requirement]:
    """The shipped set (``analysis/data/criteria/``) and, when given and present, the user's folder or file
    (``CRITERIA`` in the Makefile, ``$ROTORSTAB_CRITERIA`` in a chapter).

    Parameters
    ----------
    user : str or os.PathLike, optional
        The user's criteria folder or file; ignored when it does not exist.

    Returns
    -------
    list of Requirement
        The shipped requirements, then the user's.

    Raises
    ------
    DataError
        On a malformed file or a requirement id defined twice.
    """
    paths = [SHIPPED_DIR]
    if user and Path(user).exists():
        paths.append(Path(user))
    return load_criteria(paths)


# --------------------------------------------------------------------------------------------- evaluation
def mode_quantity(mode, quantity: str) -> float:
    """A quantity of a mode (:class:`analysis.numerics.modes.Mode`), in the unit of :data:`QUANTITIES`.

    Time to half (double) amplitude is infinite for a mode that does not decay (grow); the period and the damped
    frequency of a real mode are nan and 0.

    Parameters
    ----------
    mode : analysis.numerics.modes.Mode
        The mode.
    quantity : str
        A key of :data:`QUANTITIES`.

    Returns
    -------
    float
        The value [the unit of :data:`QUANTITIES`].

    Raises
    ------
    KeyError
        For an unknown quantity.
    """
    s = complex(mode.eigenvalue)
    sig = -s.real
    if quantity == "damping":
        return float(mode.zeta)
    if quantity == "frequency":
        return float(abs(s))
    if quantity == "damped_frequency":
        return float(abs(s.imag))
    if quantity in ("sigma", "zeta_wn"):
        return float(sig)
    if quantity == "period":
        return float(2 * math.pi / abs(s.imag)) if s.imag else float("nan")
    if quantity == "time_to_half":
        return float(math.log(2) / sig) if sig > 0 else float("inf")
    if quantity == "time_to_double":
        return float(math.log(2) / -sig) if sig < 0 else float("inf")
    if quantity == "time_constant":
        return float(-1 / s.real) if s.real else float("inf")
    raise KeyError(f"unknown quantity {quantity!r}; quantities are {list(QUANTITIES)}")


def _holds(value: float, relation: str, limit: float) -> bool:
    return {"<": value < limit, "<=": value <= limit, ">": value > limit, ">=": value >= limit}[relation]


def level_of(req: Requirement, mode) -> tuple[int | None, float, float]:
    """Level of a mode on a levels chart, with the y value and the margin to the Level 1 boundary.

    With only the Level 1 boundary given, a mode below it is Level 2 ("not Level 1").

    Parameters
    ----------
    req : Requirement
        A levels-chart requirement.
    mode : analysis.numerics.modes.Mode
        The mode.

    Returns
    -------
    level : int or None
        1, 2 or 3 (below every boundary given); None when the mode's x lies outside the digitised Level 1
        boundary.
    y : float
        The mode's value of the plane's y quantity.
    margin : float
        ``y - y_1(x)`` [unit of y]: positive inside Level 1.
    """
    xq, yq = PLANES[req.plane]
    x, y = mode_quantity(mode, xq), mode_quantity(mode, yq)
    b1 = req.boundaries[0]
    y1 = b1.at(x)
    if math.isnan(y1):
        return None, y, float("nan")
    level = 3
    for b in sorted(req.boundaries, key=lambda b: -b.level):
        yb = b.at(x)
        if not math.isnan(yb) and y >= yb:
            level = b.level
    if len(req.boundaries) == 1 and level == 3:
        level = 2  # only the Level 1 boundary is given: below it is "not Level 1" (Level 2 or worse)
    return level, y, y - y1


def row_id(chapter: str, requirement: str, mode: str, condition: str = "") -> str:
    """Stable id of a requirement row: ``<chapter>.req.<requirement>.<mode>`` (mode name made a word), with the
    flight condition after ``req.`` when a chapter evaluates several (``<chapter>.req.<condition>.<requirement>...``).

    Parameters
    ----------
    chapter, requirement, mode : str
        Chapter id, requirement id and mode name (runs outside ``[A-Za-z0-9_.+-]`` become ``_``; ``none`` when
        empty).
    condition : str
        The flight condition's word, or ``""``.

    Returns
    -------
    str
        The row id.
    """
    m = re.sub(r"[^A-Za-z0-9_.+-]+", "_", mode).strip("_") or "none"
    return f"{chapter}.req.{condition + '.' if condition else ''}{requirement}.{m}"


@dataclass
class RequirementRow:
    """One requirement held against one mode (or a requirement that applies to no mode of the model).

    Attributes
    ----------
    id : str
        Stable id (:func:`row_id`), the anchor ``req-<id>`` in the report.
    chapter, model : str
        The chapter and the model it studies.
    requirement, title, citation, source_quality : str
        The requirement's id, title, citation and the quality of its reading.
    mode : str
        Mode name, or ``""`` when no mode applies.
    quantity : str
        Quantity of :data:`QUANTITIES` (for a chart: its y quantity).
    value : float
        The mode's value [unit].
    relation : str
        The relation of the limit (``>=`` for a chart).
    limit : float
        The limit [unit] (for a chart: the Level 1 boundary at the mode's x); nan when there is none.
    unit : str
        Unit of the value, the limit and the margin.
    margin : float
        How far the value is inside the limit [unit] (negative: outside; ``value - limit`` for ``>``/``>=``,
        ``limit - value`` for ``<``/``<=``).
    verdict : str
        One of :data:`VERDICTS`.
    level : int or None
        The Level on a levels chart.
    required : bool
        Declared required for this model (a ``does not meet`` fails CI).
    reason : str
        Why the requirement does not apply, or is not evaluated.
    tolerance : str
        How far the margin may move before ``make regress`` reports it.
    sigma : float
        ``-Re(λ)`` of the mode [1/s] (nan without a mode): finite where a time to double amplitude is infinite, so
        that ``make regress`` sees a mode move even when its margin is infinite.
    """

    id: str
    chapter: str
    model: str
    requirement: str
    title: str
    citation: str
    source_quality: str
    mode: str
    quantity: str
    value: float
    relation: str
    limit: float
    unit: str
    margin: float
    verdict: str
    level: int | None = None
    required: bool = False
    reason: str = ""
    tolerance: str = f"rel {MARGIN_RTOL:g} + abs {MARGIN_ATOL:g}"
    sigma: float = float("nan")

    def to_dict(self) -> dict:
        """The row for ``results.json`` (non-finite numbers as ``"NaN"``, ``"Infinity"``; ``level`` only on a
        levels chart).

        Returns
        -------
        dict
            The fields as strict-JSON values.
        """
        def num(v):
            if v is None:
                return None
            v = float(v)
            return v if math.isfinite(v) else ("NaN" if math.isnan(v) else ("Infinity" if v > 0 else "-Infinity"))

        d = {"id": self.id, "chapter": self.chapter, "model": self.model, "requirement": self.requirement,
             "title": self.title, "citation": self.citation, "source_quality": self.source_quality,
             "mode": self.mode, "quantity": self.quantity, "value": num(self.value), "relation": self.relation,
             "limit": num(self.limit), "unit": self.unit, "margin": num(self.margin), "verdict": self.verdict,
             "sigma": num(self.sigma), "required": self.required, "reason": self.reason,
             "tolerance": self.tolerance}
        if self.level is not None:
            d["level"] = self.level
        return d


@dataclass
class Compliance:
    """The compliance table of one model: rows, the requirements held, and the assumptions stated.

    Attributes
    ----------
    rows : list of RequirementRow
        One per requirement and applicable mode (one per requirement that applies to none).
    requirements : list of Requirement
        The requirements held.
    assumptions : list of str
        Assumptions of the evaluation, in words.
    """

    rows: list
    requirements: list
    assumptions: list = field(default_factory=list)

    def to_dict(self) -> list[dict]:
        """The rows for ``results.json``.

        Returns
        -------
        list of dict
            :meth:`RequirementRow.to_dict` of each row.
        """
        return [r.to_dict() for r in self.rows]

    def counts(self) -> dict:
        """Rows per verdict.

        Returns
        -------
        dict of str to int
            For each of :data:`VERDICTS`, how many rows have it.
        """
        return {v: sum(r.verdict == v for r in self.rows) for v in VERDICTS}

    def findings(self) -> list:
        """Rows that do not meet their requirement.

        Returns
        -------
        list of RequirementRow
            The rows with verdict ``does not meet``.
        """
        return [r for r in self.rows if r.verdict == "does not meet"]

    def required_failures(self) -> list:
        """Rows of a required requirement that do not meet it.

        Returns
        -------
        list of RequirementRow
            The findings whose requirement is required of the model.
        """
        return [r for r in self.rows if r.verdict == "does not meet" and r.required]

    COLUMNS = ["requirement", "citation", "mode", "quantity", "value", "relation", "limit", "unit", "margin",
               "Level", "verdict"]

    def table_rows(self) -> list[list]:
        """Rows for the report's compliance table (cells in the order of :attr:`COLUMNS`; text is the caller's
        to escape).

        Returns
        -------
        list of list
            Per row: text cells (``"–"`` where empty), the value, limit and margin as floats [unit], the Level,
            and the verdict with its reason and ``[required]``.
        """
        out = []
        for r in self.rows:
            out.append([r.requirement, r.citation, r.mode or "–", r.quantity or "–", r.value, r.relation or "–",
                        r.limit, r.unit or "–", r.margin, r.level if r.level is not None else "–",
                        r.verdict + (f" ({r.reason})" if r.reason else "") + (" [required]" if r.required else "")])
        return out


def _axis_share(mode, axis: str) -> float:
    part = mode.participation
    rigid = {s: v for s, v in part.items() if s in sum(AXES.values(), ())}
    tot = sum(rigid.values())
    return sum(rigid.get(s, 0.0) for s in AXES[axis]) / tot if tot > 0 else 0.0


def _candidates(req: Requirement, modes) -> tuple[list, str]:
    """Modes a requirement applies to, and when none does, why."""
    out = list(modes)
    if req.mode_kind == "oscillatory":
        out = [m for m in out if m.oscillatory]
    elif req.mode_kind == "aperiodic":
        out = [m for m in out if not m.oscillatory]
    if req.period_range:
        lo, hi = req.period_range
        out = [m for m in out if (math.isnan(lo) or m.period >= lo) and (math.isnan(hi) or m.period < hi)]
    if req.modes:
        out = [m for m in out if m.name in req.modes]
    if req.exclude_modes:
        out = [m for m in out if m.name not in req.exclude_modes]
    if req.axis:
        out = [m for m in out if _axis_share(m, req.axis) >= AXIS_SHARE]
    why = "" if out else f"the model has no mode of the kind ({req.applies_to()})"
    return out, why


def evaluate(requirements: Sequence[Requirement], modes, *, flight: str, speed: float, chapter: str,
             model: str, required: Sequence[str] = (), assumptions: Sequence[str] = (),
             condition: str = "") -> Compliance:
    """Hold every requirement against the modes of one model at one flight condition.

    Parameters
    ----------
    requirements : sequence of Requirement
        The requirements to hold.
    modes : analysis.numerics.modes.ModeTable or sequence of analysis.numerics.modes.Mode
        The model's modes (named from their participation factors).
    flight : str
        ``"hover"`` or ``"forward"``: the model's flight regime.
    speed : float
        Trim airspeed [m/s] (nan when unknown: a speed range then does not exclude the model, said in the row).
    chapter, model : str
        Chapter id and model name, carried by every row.
    required : sequence of str
        Requirement ids declared required for this model: a ``does not meet`` is then a CI failure.
    assumptions : sequence of str
        Assumptions of the evaluation in words (e.g. controls fixed), stated beside the table.
    condition : str
        A word naming the flight condition when one chapter evaluates several (``hover``, ``V29``): part of the
        row ids.

    Returns
    -------
    Compliance
        One row per requirement and applicable mode; a requirement that applies to no mode gets one row
        ``not applicable`` with the reason, one whose limit was not read one row ``not evaluated``.

    Raises
    ------
    ValueError
        For a flight regime other than ``hover`` and ``forward``.
    DataError
        When a required id is not a requirement of ``requirements``.
    """
    if flight not in ("hover", "forward"):
        raise ValueError(f"flight must be 'hover' or 'forward', got {flight!r}")
    known = {r.id for r in requirements}
    unknown = sorted(set(required) - known)
    if unknown:
        raise DataError(f"required requirement ids not in the criteria: {unknown}; known: {sorted(known)}")
    rows = []
    nan = float("nan")
    for req in requirements:
        base = dict(chapter=chapter, model=model, requirement=req.id, title=req.title, citation=req.citation,
                    source_quality=req.source_quality, required=req.id in required)
        # base carries sigma per mode below; none_row gets none

        def none_row(verdict, reason, quantity=req.quantity, unit=req.unit):
            base.pop("sigma", None)
            rows.append(RequirementRow(id=row_id(chapter, req.id, "", condition), mode="", quantity=quantity, value=nan,
                                       relation=req.relation, limit=req.limit if req.limit is not None else nan,
                                       unit=unit, margin=nan, verdict=verdict, reason=reason, **base))

        if req.flight != "any" and req.flight != flight:
            none_row("not applicable", f"a {flight} model; the requirement is for "
                     f"{'hover and low speed' if req.flight == 'hover' else 'forward flight'}")
            continue
        if req.speed_range and not math.isnan(speed):
            lo, hi = req.speed_range
            if (not math.isnan(lo) and speed < lo) or (not math.isnan(hi) and speed > hi):
                none_row("not applicable", f"trim speed {speed / KNOT:.1f} kt outside the {req.speed_text}")
                continue
        cands, why = _candidates(req, modes)
        if not cands:
            none_row("not applicable", why)
            continue
        if req.limit_status != "given":
            none_row("not evaluated", f"the limit was not read from the document ({req.not_read})")
            continue
        for m in cands:
            rid = row_id(chapter, req.id, m.name, condition)
            base["sigma"] = -float(m.eigenvalue.real)
            if req.is_chart:
                level, y, margin = level_of(req, m)
                xq = PLANES[req.plane][0]
                if level is None:
                    rows.append(RequirementRow(id=rid, mode=m.name, quantity=req.quantity, value=y, relation=">=",
                                               limit=nan, unit=req.unit, margin=nan, verdict="not applicable",
                                               reason=f"{xq} {mode_quantity(m, xq):.4g} "
                                                      f"{QUANTITIES[xq][0]} outside the chart's boundary",
                                               **base))
                    continue
                rows.append(RequirementRow(id=rid, mode=m.name, quantity=req.quantity, value=y, relation=">=",
                                           limit=req.boundaries[0].at(mode_quantity(m, xq)), unit=req.unit,
                                           margin=margin, verdict="meets" if level == 1 else "does not meet",
                                           level=level, **base))
                continue
            v = mode_quantity(m, req.quantity)
            ok = _holds(v, req.relation, req.limit)
            margin = (v - req.limit) if req.relation in (">", ">=") else (req.limit - v)
            rows.append(RequirementRow(id=rid, mode=m.name, quantity=req.quantity, value=v, relation=req.relation,
                                       limit=req.limit, unit=req.unit, margin=margin,
                                       verdict="meets" if ok else "does not meet", **base))
    seen: dict = {}
    for r in rows:  # two modes of one name (never from modal_analysis, but a user's table may): ids kept unique
        seen[r.id] = seen.get(r.id, 0) + 1
        if seen[r.id] > 1:
            r.id = f"{r.id}+{seen[r.id]}"
    return Compliance(rows=rows, requirements=list(requirements), assumptions=list(assumptions))


# --------------------------------------------------------------------------------------------- per model
#: Environment variable through which the build names required requirement ids for every model (``REQUIRE`` in
#: the Makefile), space- or comma-separated.
REQUIRE_ENV = "ROTORSTAB_REQUIRE"
#: Environment variable naming the user's criteria folder or file (``CRITERIA`` in the Makefile).
CRITERIA_ENV = "ROTORSTAB_CRITERIA"


def required_of(meta: dict, file: str, env: str | None = None) -> list[str]:
    """Requirement ids declared required for a model: the model file's ``[requirements] required = [...]`` and
    the build's ``$ROTORSTAB_REQUIRE``.

    Parameters
    ----------
    meta : dict
        The model file's other tables (:attr:`analysis.io.LinearModel.meta`).
    file : str
        The model file, named in errors.
    env : str, optional
        Requirement ids required of every model, space- or comma-separated.

    Returns
    -------
    list of str
        The ids, sorted, each once.

    Raises
    ------
    DataError
        When the model file's ``requirements`` table is malformed (names the file and the field).
    """
    t = meta.get("requirements", {})
    if not isinstance(t, dict) or set(t) - {"required"}:
        raise DataError(f"{file}: field 'requirements' must be a table with one key, required = [ids]")
    req = t.get("required", [])
    if not isinstance(req, list) or not all(isinstance(s, str) and ID_WORD.fullmatch(s) for s in req):
        raise DataError(f"{file}: field 'requirements.required' must be a list of requirement ids, got {req!r}")
    extra = [s for s in re.split(r"[\s,]+", env or "") if s]
    return sorted(set(req) | set(extra))


def assert_claims(published, comp: Compliance, log, source_prefix: str = "") -> list:
    """Assert the model file's compliance claims (``[[published]] kind = "meets"``) against the compliance table.

    A claim ``value = true`` holds when the requirement was evaluated on at least one mode (of the claim's
    ``mode`` when given) and every such row meets it; ``value = false`` holds when at least one does not. A claim
    on a requirement that does not apply or was not evaluated cannot be confirmed: it does not hold. A claim that
    does not hold is ``fail`` unless the file records an ``erratum`` beside it.

    Parameters
    ----------
    published : sequence of analysis.io.PublishedValue
        The model file's published values (only ``kind = "meets"`` are used).
    comp : Compliance
        The model's compliance table.
    log : analysis.base.checks.CheckLog
        The chapter's checks; one property check is added per claim.
    source_prefix : str
        Unused: the check cites the claim's own source (no caller passes it).

    Returns
    -------
    list of analysis.base.checks.Check
        The checks made, one per claim.
    """
    out = []
    known = {q.id for q in comp.requirements}
    for p in published:
        if p.kind != "meets":
            continue
        cid = "published." + re.sub(r"[^A-Za-z0-9_.+-]+", "_", p.key)
        rows = [r for r in comp.rows if r.requirement == p.requirement and (not p.mode or r.mode == p.mode)]
        evaluated = [r for r in rows if r.verdict in ("meets", "does not meet")]
        if p.requirement not in known:
            holds, got = False, f"no requirement {p.requirement!r} in the criteria"
        elif not evaluated:
            holds, got = False, "; ".join(f"{r.verdict}: {r.reason}" for r in rows) or "no row"
        else:
            meets = all(r.verdict == "meets" for r in evaluated)
            holds = meets == p.value
            got = "; ".join(f"{r.mode}: {r.verdict} (margin {r.margin:.4g} {r.unit})" for r in evaluated)
        what = f"the {p.mode}" if p.mode else "every applicable mode"
        out.append(log.property(cid, f"{p.quantity or 'compliance claim'}: {what} "
                                f"{'meets' if p.value else 'does not meet'} {p.requirement}", got, holds,
                                f"{'meets' if p.value else 'does not meet'} {p.requirement}",
                                source=p.source, erratum=p.erratum or None))
    return out


def evaluate_review(rv, chapter: str, *, user: str | os.PathLike | None = None,
                    require: str | None = None) -> Compliance:
    """The compliance of a reviewed model (an :class:`analysis.review.Review` after its modes section): the shipped
    and the user's criteria, the flight regime and trim speed the review found, the requirements the model file
    and ``require`` declare required. For the review chapter and a command-line review (``--json``).

    Parameters
    ----------
    rv : analysis.review.Review
        With ``modes``, ``trim`` and ``flight`` filled in.
    chapter : str
        Chapter id carried by the rows.
    user : path, optional
        The user's criteria folder or file (default ``$ROTORSTAB_CRITERIA``).
    require : str, optional
        Requirement ids required of every model (default ``$ROTORSTAB_REQUIRE``).

    Returns
    -------
    Compliance
        The compliance table, with the assumptions of the evaluation (controls fixed, the flight regime and speed
        and, where it rests on estimated trim velocities, that).

    Raises
    ------
    DataError
        On a malformed criteria file or ``requirements`` table, or a required id that is not in the criteria.
    """
    m = rv.model
    user = user if user is not None else os.environ.get(CRITERIA_ENV)
    require = require if require is not None else os.environ.get(REQUIRE_ENV)
    speed = math.sqrt(sum(float(rv.trim[k]) ** 2 for k in ("U0", "V0", "W0"))) * (FT if m.units == "ft-slug"
                                                                                   else 1.0)
    assumptions = ["Controls fixed: the model's inputs are held (it has no control system), so controls-free "
                   "requirements are evaluated controls fixed only.",
                   f"Flight regime {rv.flight}, trim speed {speed:.3g} m/s ({speed / KNOT:.3g} kt) from the review's "
                   "trim; V_Y, V_NE and the IFR speeds are not in a linear model."]
    estimated = [k for k in ("U0", "V0", "W0") if str(getattr(rv, "trim_source", {}).get(k, "")).startswith(
        "inferred") and abs(float(rv.trim[k])) > 0]
    unit = FT if m.units == "ft-slug" else 1.0
    declared = math.sqrt(sum(float(rv.trim[k]) ** 2 for k in ("U0", "V0", "W0") if k not in estimated)) * unit
    if estimated and not m.flight and (declared < HOVER_SPEED) != (speed < HOVER_SPEED):
        assumptions.append(
            "The flight regime, and so which requirements apply, rests on trim velocities the file does not declare ("
            + ", ".join(f"{k} = {float(rv.trim[k]):.3g}" for k in estimated) + " in the model's velocity unit, "
            "estimated from the velocity terms with the aerodynamic part neglected): declare flight = \"hover\" or "
            "\"forward\" (or the trim) in the model file to settle it.")
    return evaluate(shipped_criteria(user), rv.modes, flight=rv.flight, speed=speed, chapter=chapter, model=m.name,
                    required=required_of(m.meta, str(m.file), require), assumptions=assumptions)


def main(argv=None) -> int:
    """``python -m analysis.requirements.criteria check [FILE or FOLDER ...]``: validate criteria files (default: the shipped
    set), print each requirement with its citation and limit; exit status 1 on the first malformed file.

    Parameters
    ----------
    argv : sequence of str, optional
        ``["check", path, ...]`` (default ``sys.argv[1:]``).

    Returns
    -------
    int
        0 when every file is valid, 1 otherwise (the error on stderr).
    """
    import argparse
    import sys

    ap = argparse.ArgumentParser(description="Validate criteria files (requirements as data).")
    ap.add_argument("command", choices=["check"])
    ap.add_argument("paths", nargs="*", type=Path, help="criteria files or folders (default: the shipped set)")
    args = ap.parse_args(argv)
    try:
        reqs = load_criteria(args.paths or [SHIPPED_DIR])
    except DataError as exc:
        print(f"[criteria] ERROR: {exc}", file=sys.stderr)
        return 1
    for r in reqs:
        print(f"{r.id}: {r.citation}; {r.source_quality}; applies to {r.applies_to()}; {r.limit_text()}")
    print(f"[criteria] {len(reqs)} requirements valid")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

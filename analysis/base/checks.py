"""Checks: asserted numbers with their source, tolerance and verdict."""

from __future__ import annotations

import html
import json
import math
import os
import re
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from analysis.base.assignment import min_cost_assignment
__all__ = ["Check", "CheckLog", "CheckError", "VERDICTS", "ENTRY_ROLES", "load_checks", "verdict_of", "safe_id",
           "ID_WORD", "nearest_pairing", "STRICT_ENV", "strict_from_env"]

#: The four verdicts, in the order the report lists them: ``pass``; ``query`` (a typical expectation, one the
#: source states for a usual configuration, does not hold: a question for the supplier of the model, not a failure);
#: ``erratum`` (it does not hold and the chapter or the model file explains why); ``fail`` (the model or the source
#: is wrong).
VERDICTS = ("pass", "query", "erratum", "fail")
#: Roles of an entry a failed check names: ``at fault`` (the check finds it wrong), ``ambiguous`` (it or another
#: entry named is wrong, and the observations present cannot tell which).
ENTRY_ROLES = ("at fault", "ambiguous")

#: Environment variable (``STRICT=1`` of the Makefile) that makes a ``query`` fail the build as a ``fail`` does.
STRICT_ENV = "ROTORSTAB_STRICT"


def strict_from_env() -> bool:
    """Whether ``$ROTORSTAB_STRICT`` asks for queries to fail the build (set, and not ``0``, ``no``, ``false``).

    Returns
    -------
    bool
        True when a query is to count as a failure.
    """
    return os.environ.get(STRICT_ENV, "").strip().lower() not in ("", "0", "no", "false")


#: Environment variable through which the build tells a chapter where to write its checks.
CHECKS_OUT_ENV = "ROTORSTAB_CHECKS_OUT"


def safe_id(name: str) -> str:
    """A name (e.g. a state's) as a check-id word: rigid-body names are kept, other characters become ``_``.

    Parameters
    ----------
    name : str
        Any text.

    Returns
    -------
    str
        ``name`` with every character outside ``[A-Za-z0-9_]`` replaced by ``_`` (``"_"`` for an empty name).
    """
    return re.sub(r"[^A-Za-z0-9_]", "_", name) or "_"


def nearest_pairing(ref, values, rtol: float = 0.0, atol: float = 0.0) -> np.ndarray:
    """The order of ``values`` that pairs each element of ``ref`` with its nearest counterpart (a set compared as a
    set): the assignment that minimises the sum of distances scaled by ``atol + rtol |ref|`` (Hungarian method).

    Parameters
    ----------
    ref, values : array_like, shape (n,)
        Two sets of real or complex numbers [same unit].
    rtol, atol : float
        The comparison's tolerance [-], [unit]; only its scale matters (both 0: plain distances).

    Returns
    -------
    numpy.ndarray of int, shape (n,)
        ``values[order][k]`` is the counterpart of ``ref[k]``.
    """
    ref, values = np.asarray(ref).ravel(), np.asarray(values).ravel()
    scale = atol + rtol * np.abs(ref)
    scale = np.where(scale > 0, scale, 1.0)
    cost = np.abs(ref[:, None] - values[None, :]) / scale[:, None]
    rows, cols = min_cost_assignment(cost)
    order = np.empty(len(ref), dtype=int)
    order[rows] = cols
    return order


class CheckError(ValueError):
    """A check was declared wrongly (duplicate id, missing source, non-finite value...)."""


def verdict_of(holds: bool, erratum: str | None, query: str | None = None) -> tuple[str, str]:
    """Verdict of a check from whether it holds, whether an erratum explanation is given, and whether what it
    checks is only typical (a question to put to the supplier when it does not hold).

    Parameters
    ----------
    holds : bool
        Whether the computed value agrees with the published value (within tolerance) or the claimed property.
    erratum : str or None
        The finding about the source that explains a disagreement (or the supplier's answer to a query).
    query : str or None
        For an expectation the source states as typical, not as a law: the question the reviewer puts to the
        supplier when it does not hold, with the argument and what would explain it.

    Returns
    -------
    verdict, note : str, str
        ``pass`` if it holds and no erratum was recorded; ``erratum`` if it does not hold and the chapter (or the
        file) explains why; ``query`` if it does not hold, is only typical and nothing explains it (the note is the
        question); ``fail`` otherwise. A recorded erratum on a check that holds is a stale explanation: ``fail``.
    """
    if holds and not erratum:
        return "pass", ""
    if not holds and erratum:
        return "erratum", erratum
    if holds and erratum:
        return "fail", "an erratum is recorded but the value holds: the explanation is stale"
    if query:
        return "query", query
    return "fail", "does not hold and no explanation is recorded"


#: The characters of an id word: a check id, a chapter id (from a model file's name), a requirement id, a model
#: file's name (it becomes a chapter id, a file name in build/ and a make target).
ID_WORD = re.compile(r"[A-Za-z0-9_.+-]+")


def _plain(value: Any) -> Any:
    """Convert numpy scalars/arrays/complex numbers to strict-JSON values (non-finite floats as ``"NaN"``,
    ``"Infinity"``, ``"-Infinity"``)."""
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()]
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, (np.bool_, bool)):
        return bool(value)
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (complex, np.complexfloating)):
        return {"re": _plain(float(np.real(value))), "im": _plain(float(np.imag(value)))}
    if isinstance(value, (np.floating, float)):
        v = float(value)
        if not math.isfinite(v):  # strict JSON has no NaN or Infinity: written as the strings JavaScript prints
            return "NaN" if math.isnan(v) else ("Infinity" if v > 0 else "-Infinity")
        return v
    return value


def _fmt(value: Any, digits: int = 5) -> str:
    """Short human-readable form of a check value."""
    if isinstance(value, dict) and set(value) == {"re", "im"}:
        re, im = value["re"], value["im"]
        if isinstance(re, str) or isinstance(im, str):  # a non-finite part
            return f"{_fmt(re, digits)} + ({_fmt(im, digits)})j"
        return f"{re:.{digits}g} {'+' if im >= 0 else '-'} {abs(im):.{digits}g}j"
    if isinstance(value, list):
        return "[" + ", ".join(_fmt(v, digits) for v in value) + "]"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    return str(value)


@dataclass
class Check:
    """One asserted number or claim of a chapter.

    Attributes
    ----------
    id : str
        Stable identifier, ``<chapter>.<local id>``; the report links to it as ``#check-<id>``.
    chapter : str
        Chapter id (the chapter file's stem without its number prefix).
    source : str
        Where the published value or claim comes from, e.g. ``eq. (3.25)``, ``Fig. 3.1``, ``Sect. 3.5 text``.
    quantity : str
        The quantity in words, with its unit.
    computed : Any
        The value computed at build time.
    published : Any
        The published value, or the expected property in words (e.g. ``< 0``).
    tolerance : str
        The tolerance in words (``rel 1e-3``, ``abs 5e-4``, ``property``).
    verdict : str
        One of :data:`VERDICTS`.
    holds : bool
        Whether the computed value agrees with the published one.
    unit : str
        Unit of the computed and published values (``1/s``, ``ft/s^2``, ``-``).
    note : str
        For an erratum: the finding about the source, with the arithmetic; for a query: the question to the
        supplier; for a fail: why it failed.
    entries : list of [str, str], optional
        For a check about matrix entries: the entries it judged, each ``[row state, column state or input]``; for a
        failed check, the entries it finds at fault.
    implied : Any, optional
        For an entry at fault: the value the rest of the model implies for it [unit].
    error_class : str, optional
        For an entry at fault: the transcription error it matches within accuracy (``"sign flip"`` ...).
    roles : list of str, optional
        For a failed check that names entries: each entry's role, in the order of ``entries``: ``"at fault"``
        (the check finds it wrong) or ``"ambiguous"`` (it or another entry named is wrong, and the observations
        present cannot tell which).
    unordered : bool, optional
        The value is a set (eigenvalues, roots): its order means nothing, and regression matches its elements to
        the accepted ones by nearness, never by position.
    spread : str, optional
        For a value whose last digits depend on the machine more than ``property``'s default allows (a
        diagnostic ill-conditioned by construction): how far regression lets it move (``"abs 0.002"``), derived
        from its conditioning; ``spread_basis`` says how.
    spread_basis : str, optional
        The derivation of ``spread``, in words with its numbers.
    """

    id: str
    chapter: str
    source: str
    quantity: str
    computed: Any
    published: Any
    tolerance: str
    verdict: str
    holds: bool
    unit: str = ""
    note: str = ""
    entries: list | None = None
    implied: Any = None
    error_class: str = ""
    roles: list | None = None
    unordered: bool = False
    spread: str = ""
    spread_basis: str = ""

    def to_dict(self) -> dict:
        """The check as a JSON-serialisable dict (the keys of ``results.json``; ``entries``, ``implied`` and
        ``error_class`` only where they apply).

        Returns
        -------
        dict
            The fields as strict-JSON values: numpy values as Python numbers, complex values as ``{"re", "im"}``,
            non-finite floats as the strings ``"NaN"``, ``"Infinity"``, ``"-Infinity"``.
        """
        d = {k: _plain(v) for k, v in asdict(self).items()}
        for k in ("entries", "implied", "error_class", "roles", "spread", "spread_basis"):
            if d[k] is None or d[k] == "":
                del d[k]
        if not d["unordered"]:
            del d["unordered"]
        return d

    def _repr_html_(self) -> str:
        # a check shown on its own carries no anchor: its anchored row is in log.table() or log.save()
        return _checks_html([self], anchors=False)


def _checks_html(checks: list[Check], anchors: bool = True) -> str:
    """Checks as an HTML table; with ``anchors`` each row carries the id ``check-<id>`` the report links to."""
    rows = []
    for c in checks:
        d = c.to_dict()
        unit = f" {html.escape(c.unit)}" if c.unit and c.unit != "-" else ""
        note = f'<div class="check-note">{html.escape(c.note)}</div>' if c.note else ""
        spread = (f'<div class="check-note">regression: within {html.escape(c.spread)}'
                  + (f" ({html.escape(c.spread_basis)})" if c.spread_basis else "") + "</div>") if c.spread else ""
        rows.append(
            f'<tr class="check verdict-{c.verdict}"'
            + (f' id="check-{html.escape(c.id)}">' if anchors else ">") +
            f'<td class="check-id"><code>{html.escape(c.id)}</code></td>'
            f"<td>{html.escape(c.quantity)}{note}</td>"
            f"<td>{html.escape(c.source)}</td>"
            f'<td class="num">{html.escape(_fmt(d["computed"]))}{unit}</td>'
            f'<td class="num">{html.escape(_fmt(d["published"]))}</td>'
            f"<td>{html.escape(c.tolerance)}{spread}</td>"
            f'<td class="verdict"><span class="badge badge-{c.verdict}">{c.verdict}</span></td></tr>'
        )
    return (
        '<table class="checks"><thead><tr><th scope="col">check</th><th scope="col">quantity</th>'
        '<th scope="col">source</th><th scope="col">computed</th><th scope="col">published / expected</th>'
        '<th scope="col">tolerance</th><th scope="col">verdict</th></tr></thead>'
        "<tbody>" + "".join(rows) + "</tbody></table>"
    )


def _entries(entries, cid: str) -> list | None:
    """Matrix entries of a check as ``[[row, col], ...]`` of state/input names (None when not given)."""
    if entries is None:
        return None
    out = []
    for e in entries:
        if not (isinstance(e, (tuple, list)) and len(e) == 2 and all(isinstance(n, str) for n in e)):
            raise CheckError(f"check {cid!r}: each entry must be a (row, column) pair of names, got {e!r}")
        out.append([e[0], e[1]])
    return out


class _CheckTable:
    """Displayable group of checks (rendered as one table in the chapter)."""

    def __init__(self, checks: list[Check]):
        self.checks = list(checks)

    def _repr_html_(self) -> str:
        return _checks_html(self.checks) if self.checks else ""

    def __len__(self) -> int:
        return len(self.checks)

    def __repr__(self) -> str:  # the notebook's text/plain: the same on every run (the default shows an address)
        return f"<table of {len(self.checks)} checks>"


@dataclass
class CheckLog:
    """The checks of one chapter, in the order they were made.

    Parameters
    ----------
    chapter : str
        Chapter id; every check id is prefixed with it.
    checks : list of Check, optional
        Checks already made (empty by default); :meth:`compare` and :meth:`property` append to it.
    requirements : list of dict, optional
        Requirement rows (``analysis.requirements.RequirementRow.to_dict()``) the chapter evaluated (empty by default).
    sets : list of dict, optional
        Model sets the chapter reviewed (``analysis.review.sets``; empty by default).
    responses : list of dict, optional
        Responses to the controls the chapter computed (``analysis.numerics.responses`` records; empty by default).

    Examples
    --------
    >>> log = CheckLog("demo")
    >>> c = log.compare("g", "gravity [ft/s^2]", 32.174, 32.2, source="Sect. 3.5 text", unit="ft/s^2", atol=0.05)
    >>> c.verdict
    'pass'
    """

    chapter: str
    checks: list[Check] = field(default_factory=list)
    _shown: int = 0
    #: Requirement rows (``analysis.requirements.RequirementRow.to_dict()``) the chapter evaluated; written with the
    #: checks, gathered into ``results.json``'s ``requirements``. Not checks: they carry no pass/fail verdict.
    requirements: list = field(default_factory=list)
    #: Model sets reviewed by the chapter (analysis.review.sets), gathered into ``results.json``'s ``sets``.
    sets: list = field(default_factory=list)
    #: Responses to the controls and the ADS-33 quantities read from them (the ``to_record()`` of
    #: ``analysis.numerics.responses`` results, with units), gathered into ``results.json``'s ``responses``. Not
    #: checks: computed quantities without a verdict.
    responses: list = field(default_factory=list)

    def _add(self, local_id: str, quantity: str, source: str, computed, published, tolerance: str,
             holds: bool, unit: str, erratum: str | None, entries=None, implied=None, error_class: str = "",
             unordered: bool = False, spread: str = "", spread_basis: str = "", query: str | None = None,
             roles=None) -> Check:
        if not isinstance(local_id, str) or not ID_WORD.fullmatch(local_id):
            raise CheckError(f"chapter {self.chapter!r}: check id {local_id!r} must be a non-empty word of letters, "
                             "digits and _ . + - (it is an HTML id, a URL fragment, a PDF destination and a JUnit "
                             "name)")
        if not ID_WORD.fullmatch(self.chapter):
            raise CheckError(f"chapter id {self.chapter!r} must be a word of letters, digits and _ . + -")
        cid = f"{self.chapter}.{local_id}"
        if any(c.id == cid for c in self.checks):
            raise CheckError(f"duplicate check id {cid!r} in chapter {self.chapter!r}")
        if not source or not source.strip():
            raise CheckError(f"check {cid!r}: a source (equation, figure, table or text) is required")
        if not quantity or not quantity.strip():
            raise CheckError(f"check {cid!r}: the quantity must be described in words")
        verdict, note = verdict_of(bool(holds), erratum, query)
        ents = _entries(entries, cid)
        if roles is not None and (ents is None or len(roles) != len(ents) or
                                  any(r not in ENTRY_ROLES for r in roles)):
            raise CheckError(f"check {cid!r}: roles must give one of {ENTRY_ROLES} per entry, got {roles!r}")
        # a failed check names its entries with their roles (at fault, unless the check says ambiguous)
        roles = (list(roles) if roles is not None else ["at fault"] * len(ents)) if verdict == "fail" and ents \
            else None
        check = Check(id=cid, chapter=self.chapter, source=source, quantity=quantity, computed=_plain(computed),
                      published=_plain(published), tolerance=tolerance, verdict=verdict, holds=bool(holds),
                      unit=unit, note=note, entries=ents, implied=_plain(implied),
                      error_class=error_class or "", roles=roles, unordered=bool(unordered), spread=spread,
                      spread_basis=spread_basis or "")
        self.checks.append(check)
        return check

    def compare(self, id: str, quantity: str, computed, published, *, source: str, unit: str = "",
                rtol: float = 0.0, atol: float = 0.0, erratum: str | None = None, entries=None, implied=None,
                error_class: str = "", unordered: bool = False, roles=None) -> Check:
        """Check that a computed number (or array) agrees with a published one.

        Holds when ``|computed - published| <= atol + rtol * |published|`` elementwise (complex values allowed);
        with ``unordered``, after each published element is paired with its nearest computed one.

        Parameters
        ----------
        id : str
            Local id, unique in the chapter.
        quantity : str
            The quantity in words, with its unit.
        computed, published : float, complex or array_like
            Values in the same unit ``unit``.
        source : str
            Citation of the published value.
        unit : str
            Unit of both values.
        rtol, atol : float
            Relative and absolute tolerance [-] and [unit]; at least one must be positive.
        erratum : str, optional
            Explanation recorded when the published value does not hold (a finding about the source).
        entries : sequence of (str, str), optional
            The matrix entries the check judges, ``[(row, col), ...]`` by state or input name.
        implied : float or array_like, optional
            For an entry at fault: the value the rest of the model implies for it [unit].
        error_class : str, optional
            For an entry at fault: the transcription error it matches (see :class:`Check`).
        unordered : bool, optional
            ``computed`` and ``published`` are 1-D sets (eigenvalues, roots): compared after pairing, and regressed
            as sets (see :class:`Check`).
        roles : sequence of str, optional
            Per entry, ``"at fault"`` or ``"ambiguous"``, kept when the check fails (default: every entry of a
            failed check at fault; see :class:`Check`).

        Returns
        -------
        Check
            The check, appended to :attr:`checks`.

        Raises
        ------
        CheckError
            When neither tolerance is positive, the shapes of ``computed`` and ``published`` differ, the id is not
            a word of letters, digits and ``_ . + -`` or is already used, or the source or quantity is empty.
        """
        if rtol < 0 or atol < 0 or (rtol == 0 and atol == 0):
            raise CheckError(f"check {self.chapter}.{id}: give a positive rtol or atol")
        c = np.asarray(computed)
        p = np.asarray(published)
        if c.shape != p.shape:
            raise CheckError(f"check {self.chapter}.{id}: computed shape {c.shape} != published shape {p.shape}")
        if unordered:
            if c.ndim != 1:
                raise CheckError(f"check {self.chapter}.{id}: an unordered value must be 1-D, got shape {c.shape}")
            if np.all(np.isfinite(c)) and np.all(np.isfinite(p)):
                c = c[nearest_pairing(p, c, rtol, atol)]
        # A NaN never agrees with anything: such a check fails (or is an erratum if explained).
        finite = bool(np.all(np.isfinite(c)) and np.all(np.isfinite(p)))
        holds = finite and bool(np.all(np.abs(c - p) <= atol + rtol * np.abs(p)))
        parts = []
        if rtol:
            parts.append(f"rel {rtol:g}")
        if atol:
            parts.append(f"abs {atol:g}")
        return self._add(id, quantity, source, computed, published, " + ".join(parts), holds, unit, erratum,
                         entries, implied, error_class, unordered, roles=roles)


    def property(self, id: str, quantity: str, computed, holds: bool, expected: str, *, source: str,
                 unit: str = "", erratum: str | None = None, entries=None, implied=None,
                 error_class: str = "", unordered: bool = False, spread: tuple[float, float] | None = None,
                 spread_basis: str = "", query: str | None = None, roles=None) -> Check:
        """Check a claimed property (a sign, an ordering, a qualitative statement) of a computed value.

        Parameters
        ----------
        id : str
            Local id, unique in the chapter.
        quantity : str
            The quantity in words, with its unit.
        computed : Any
            The computed value the property is about (shown in the report) [unit].
        holds : bool
            Whether the property holds, evaluated by the chapter's code.
        expected : str
            The property in words, e.g. ``"< 0"`` or ``"complex pair, real part > 0"``.
        source : str
            Citation of the claim (equation, figure, table, text or physical argument).
        unit : str
            Unit of ``computed``.
        erratum : str, optional
            Explanation recorded when the property does not hold (a finding about the source).
        entries : sequence of (str, str), optional
            The matrix entries the check judges, ``[(row, col), ...]`` by state or input name.
        implied : float or array_like, optional
            For an entry at fault: the value the rest of the model implies for it [unit].
        error_class : str, optional
            For an entry at fault: the transcription error it matches (see :class:`Check`).
        unordered : bool, optional
            ``computed`` is a set (eigenvalues, roots): regressed as a set (see :class:`Check`).
        spread : (float, float), optional
            ``(rtol, atol)`` [-], [unit]: how far regression lets the value move between machines, for a value
            ill-conditioned by construction (default: :data:`analysis.base.config.REGRESS_PROPERTY`).
        spread_basis : str, optional
            How ``spread`` was derived (required with it).
        query : str, optional
            For a property the source states as typical (it depends on the configuration), not as a law: the
            question to the supplier. When the property does not hold and no erratum explains it, the verdict is
            ``query``, not ``fail``.
        roles : sequence of str, optional
            Per entry, ``"at fault"`` or ``"ambiguous"`` (as for :meth:`compare`).

        Returns
        -------
        Check
            The check, appended to :attr:`checks`.

        Raises
        ------
        CheckError
            When ``spread`` is given without its basis or with a negative or non-finite part, or
            ``holds`` is an array rather than one bool, or the id, source or quantity is invalid (as for
            :meth:`compare`).
        """
        if isinstance(holds, (np.ndarray, list, tuple)):
            raise CheckError(f"check {self.chapter}.{id}: 'holds' must be one bool, not an array")
        text = ""
        if spread is not None:
            r, a = (float(x) for x in spread)
            if not (math.isfinite(r) and math.isfinite(a) and r >= 0 and a >= 0 and r + a > 0):
                raise CheckError(f"check {self.chapter}.{id}: spread must be (rtol, atol), finite, >= 0, not both 0")
            if not spread_basis or not spread_basis.strip():
                raise CheckError(f"check {self.chapter}.{id}: a spread needs its basis (how it was derived)")
            text = " + ".join(([f"rel {r:.3g}"] if r else []) + ([f"abs {a:.3g}"] if a else []))
        return self._add(id, quantity, source, computed, expected, "property", bool(holds), unit, erratum,
                         entries, implied, error_class, unordered, text, spread_basis if spread else "", query,
                         roles)

    def table(self) -> _CheckTable:
        """Displayable table of the checks made since the previous call.

        Returns
        -------
        object
            An object with ``_repr_html_`` (one HTML table of the new checks, empty when there are none) and
            ``len``.
        """
        new = self.checks[self._shown:]
        self._shown = len(self.checks)
        return _CheckTable(new)

    def counts(self) -> dict[str, int]:
        """Number of checks per verdict.

        Returns
        -------
        dict of str to int
            For each of :data:`VERDICTS`, how many checks have it.
        """
        return {v: sum(c.verdict == v for c in self.checks) for v in VERDICTS}

    def save(self, path: str | os.PathLike | None = None, *, meta: dict | None = None) -> _CheckTable:
        """Write the checks to JSON (path from ``$ROTORSTAB_CHECKS_OUT`` when run by the build).

        ``meta``, a JSON-serialisable dict, is saved beside the checks for the report's front matter (a model
        review's title, sources, modes and check power: :func:`analysis.present.docmeta.review_meta`).

        Parameters
        ----------
        path : str or os.PathLike, optional
            File to write; by default ``$ANALYSIS_CHECKS_OUT``, else ``build/checks/<chapter>.json``.
        meta : dict, optional
            Front-matter data to save beside the checks.

        Returns
        -------
        object
            The table of the checks not yet displayed (as :meth:`table`), so that every check appears in the
            chapter.
        """
        path = path or os.environ.get(CHECKS_OUT_ENV) or Path("build") / "checks" / f"{self.chapter}.json"
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp")
        data = {"chapter": self.chapter, "checks": [c.to_dict() for c in self.checks]}
        if meta:
            data["meta"] = meta
        if self.requirements:
            data["requirements"] = self.requirements
        if self.sets:
            data["sets"] = self.sets
        if self.responses:
            data["responses"] = self.responses
        tmp.write_text(json.dumps(data, indent=1, allow_nan=False))
        tmp.replace(path)
        return self.table()


def load_checks(path: str | os.PathLike) -> dict:
    """Read a chapter's checks file written by :meth:`CheckLog.save`.

    Parameters
    ----------
    path : str or os.PathLike
        The checks file (JSON).

    Returns
    -------
    dict
        The file's object: ``chapter``, ``checks`` (a list of dicts with the keys of :meth:`Check.to_dict`) and,
        where saved, ``meta``, ``requirements``, ``sets`` and ``responses``.

    Raises
    ------
    CheckError
        When the file is missing or malformed (names the file and what was expected).
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise CheckError(f"{path}: checks file missing (did the chapter call log.save() in its last cell?)")
    except json.JSONDecodeError as exc:
        raise CheckError(f"{path}: not valid JSON ({exc})") from None
    if not isinstance(data, dict) or "checks" not in data or "chapter" not in data:
        raise CheckError(f"{path}: expected an object with keys 'chapter' and 'checks'")
    required = {"id", "chapter", "source", "quantity", "computed", "published", "tolerance", "verdict"}
    for i, c in enumerate(data["checks"]):
        missing = required - set(c)
        if missing:
            raise CheckError(f"{path}: checks[{i}] lacks {sorted(missing)}")
        if c["verdict"] not in VERDICTS:
            raise CheckError(f"{path}: checks[{i}].verdict is {c['verdict']!r}, expected one of {VERDICTS}")
    return data


"""Eigenvalues, damping, participation factors and mode naming of a linear model.

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook: the state order of
   eq. (3.8) (Sect. 3.3) the signatures name, and the modes of Sects. 3.5 and 3.6 (heave, phugoid, roll/pitch
   oscillation, Dutch roll, spiral).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np

from analysis.base.assignment import min_cost_assignment
from analysis.base.config import CARRIER_SHARE, MODE_NAME_SHARE
from analysis.base.states import RIGID_BODY_STATES

__all__ = ["SIGNATURES", "SWAY_SIGNATURE", "REVIEW_SIGNATURES", "FLIGHTS", "applicable", "signature_states",
           "carriers", "carrier_name", "rigid_body_name", "CARRIER_KINDS", "DEFECTIVE_CONDITION", "Mode", "ModeTable", "damp", "participation_factors",
           "eigen_analysis", "modal_analysis", "extra_mode_name", "track_eigenvalues", "match_modes", "mac", "min_cost_assignment"]

#: Condition number of an eigenvalue [-] (``1 / |l^H r|`` with unit left and right eigenvectors) from which it is
#: read as defective or nearly so: 1/sqrt(eps), about 6.7e7. There the first-order error bound of the computed
#: eigenvalue, condition x eps x ||A||, reaches sqrt(eps) ||A||, the split that rounding gives an exact 2x2 Jordan
#: block: in double precision the eigenvalue cannot be told from a defective one, its eigenvector is not
#: independent of its neighbours', and participation factors and the mode name drawn from them are uncertain.
#: (The project's models have condition numbers below 1e3.)
DEFECTIVE_CONDITION = 1.0 / np.sqrt(np.finfo(float).eps)

#: Mode signatures used to name modes from their eigenvectors: for each name, whether the mode is oscillatory,
#: the states the name speaks of and how they must be present, the flight regime it belongs to and what it rests on.
#:
#: * ``states``: every one must be a state of the model (a name never speaks of a state the model lacks);
#: * ``any_of``: at least one of them must be a state of the model (``pitch-surge``: the pitch rate or attitude);
#: * ``also``: states that may carry the mode beside them (the phugoid's w);
#: * ``flight``: ``"hover"`` or ``"forward"`` when the name belongs to one regime (the phugoid, short period, Dutch
#:   roll and spiral are forward-flight modes; the pitch-surge and roll-sway oscillations their hover counterparts),
#:   absent when it belongs to both;
#: * ``alias``, ``alias_source``: what the source chapter calls the mode in that regime, and where (shown beside
#:   the name; a published value of the mode may name it either way);
#: * ``basis``: what the name rests on.
#:
#: A mode gets the name whose states (all three lists, those present) carry the largest share of its participation,
#: among names of its kind (real or oscillatory), each name once, and only when that share is at least
#: :data:`analysis.base.config.MODE_NAME_SHARE`; otherwise it is named by the states that carry it
#: (:func:`carrier_name`).
SIGNATURES = {
    "heave": {"oscillatory": False, "states": ("w",),
              "basis": "a real mode carried by the vertical velocity (Sect. 3.5: the heave mode)"},
    "pitch": {"oscillatory": False, "states": ("q",),
              "basis": "a real mode carried by the pitch rate (Sect. 3.5: the pitch mode)"},
    "phugoid": {"oscillatory": True, "states": ("u", "theta"), "also": ("w",), "flight": "forward",
                "basis": "the long-period exchange of speed and pitch attitude in forward flight (Sect. 3.6 names "
                         "the AF25B's)"},
    "short period": {"oscillatory": True, "states": ("w", "q"), "flight": "forward",
                     "basis": "the angle-of-attack (w) and pitch-rate oscillation of forward flight"},
    "pitch-surge oscillation": {"oscillatory": True, "states": ("u",), "any_of": ("q", "theta"), "flight": "hover",
                                "alias": "phugoid", "alias_source": "Sect. 3.5, by analogy with forward flight",
                                "basis": "the oscillation of fore-aft velocity and pitch at hover, named by the "
                                         "states that carry it"},
    "roll/pitch oscillation": {"oscillatory": True, "states": ("p", "q"),
                               "basis": "the coupled roll and pitch rate oscillation of a hingeless rotor's hub "
                                        "moments (Sect. 3.6)"},
    "roll": {"oscillatory": False, "states": ("p",),
             "basis": "a real mode carried by the roll rate (Sect. 3.5: the roll mode)"},
    "yaw": {"oscillatory": False, "states": ("r",),
            "basis": "a real mode carried by the yaw rate (Sect. 3.5: the yaw mode)"},
    "spiral": {"oscillatory": False, "states": ("phi",), "also": ("psi",), "flight": "forward",
               "basis": "the slow real mode of bank and heading in forward flight (Sect. 3.6 names the AF25B's)"},
    "Dutch roll": {"oscillatory": True, "states": ("v", "r"), "flight": "forward",
                   "basis": "the sideslip and yaw-rate oscillation of forward flight (Sect. 3.6 names the AF25B's)"},
    "roll-sway oscillation": {"oscillatory": True, "states": ("v",), "any_of": ("p", "phi"), "flight": "hover",
                              "alias": "Dutch roll", "alias_source": "Sect. 3.5, by analogy with forward flight",
                              "basis": "the oscillation of side velocity and roll at hover, named by the states "
                                       "that carry it"},
}
#: A real mode carried by the side velocity alone: the sway subsidence of a hover model.
SWAY_SIGNATURE = {"sway": {"oscillatory": False, "states": ("v",),
                           "basis": "a real mode carried by the side velocity"}}
#: Mode signatures of the generic review: :data:`SIGNATURES` with the sway subsidence.
REVIEW_SIGNATURES = {**SIGNATURES, **SWAY_SIGNATURE}
#: The flight regimes a signature may belong to.
FLIGHTS = ("hover", "forward")


def applicable(signatures: dict, states: Sequence[str], flight: str | None = None) -> dict:
    """The signatures whose names fit a model: every ``states`` entry present, one of ``any_of`` present, and the
    regime the model's, when the signature belongs to one (see :data:`SIGNATURES`).

    Parameters
    ----------
    signatures : dict
        Mode signatures (:data:`SIGNATURES` format).
    states : sequence of str
        The model's states.
    flight : {"hover", "forward"} or None
        The model's flight regime; None when unknown: a name that belongs to one regime is then not given.

    Returns
    -------
    dict
        The applicable signatures, in their order.

    Raises
    ------
    ValueError
        When ``flight`` is not one of :data:`FLIGHTS` or None.
    """
    if flight is not None and flight not in FLIGHTS:
        raise ValueError(f"flight must be one of {FLIGHTS} or None, got {flight!r}")
    have = set(states)
    out = {}
    for name, sig in signatures.items():
        if not set(sig["states"]) <= have:
            continue
        if sig.get("any_of") and not have & set(sig["any_of"]):
            continue
        if sig.get("flight") and sig["flight"] != flight:
            continue
        out[name] = sig
    return out


def signature_states(sig: dict) -> tuple:
    """All the states a signature's score counts: ``states``, ``any_of`` and ``also``.

    Parameters
    ----------
    sig : dict
        One signature (:data:`SIGNATURES` format).

    Returns
    -------
    tuple of str
        The states, in that order.
    """
    return tuple(sig["states"]) + tuple(sig.get("any_of", ())) + tuple(sig.get("also", ()))


#: The kinds a descriptive name (:func:`carrier_name`) begins with: an oscillation, or a real mode by its
#: stability.
CARRIER_KINDS = {"stable": "subsidence", "unstable": "divergence", "neutral": "neutral mode",
                 "oscillatory": "oscillation"}


def carriers(part: dict, share: float | None = None, k: int = 3) -> list:
    """The states that carry a mode: participation at least ``share`` (the largest always), largest first.

    Parameters
    ----------
    part : dict of str to float
        Participation of each state in the mode [-].
    share : float, optional
        Least participation of a carrying state [-] (default :data:`analysis.base.config.CARRIER_SHARE`).
    k : int
        Most states listed.

    Returns
    -------
    list of str
        State names, largest participation first (ties by name).
    """
    share = CARRIER_SHARE if share is None else share
    top = sorted(part.items(), key=lambda kv: (-kv[1], kv[0]))
    return [s for n, (s, v) in enumerate(top[:k]) if n == 0 or v >= share]


def rigid_body_name(name: str, signatures: dict | None = None) -> bool:
    """Whether a mode name is a rigid-body one: a signature's (:data:`REVIEW_SIGNATURES` by default) or a name by
    carrying states (:func:`carrier_name`), as opposed to a mode of the extra states (:func:`extra_mode_name`).

    Parameters
    ----------
    name : str
        The mode's name.
    signatures : dict, optional
        The signatures the modes were named with.

    Returns
    -------
    bool
        True for ``"phugoid"`` or ``"oscillation in w, q"``, False for ``"b1 mode (with p)"``.
    """
    return name in (signatures or REVIEW_SIGNATURES) or name.split(" in ")[0] in CARRIER_KINDS.values()


def carrier_name(part: dict, oscillatory: bool, stability: str = "stable") -> str:
    """A mode's name when no signature fits: its kind and the states that carry it (:func:`carriers`), e.g.
    ``"oscillation in w, q"``, ``"subsidence in v, r"`` (real, stable), ``"divergence in phi"`` (real,
    unstable) or ``"neutral mode in psi"`` (a zero root).

    Parameters
    ----------
    part : dict of str to float
        Participation of each state in the mode [-].
    oscillatory : bool
        A complex pair.
    stability : {"stable", "unstable", "neutral"}
        For a real mode: a negative, positive or zero eigenvalue (within its accuracy).

    Returns
    -------
    str
        The descriptive name.
    """
    kind = CARRIER_KINDS["oscillatory" if oscillatory else stability]
    return f"{kind} in {', '.join(carriers(part))}"


def damp(eigenvalues) -> tuple[np.ndarray, np.ndarray]:
    """Natural frequency and damping ratio of continuous-time poles (the convention of MATLAB's ``damp``).

    Parameters
    ----------
    eigenvalues : array_like of complex
        Poles s [rad/s].

    Returns
    -------
    wn : ndarray
        Natural frequency ``|s|`` [rad/s].
    zeta : ndarray
        Damping ratio ``-Re(s) / |s|`` [-]; a real pole has ``zeta = -sign(s)``, and a pole at the origin has
        ``zeta = nan`` (undefined).
    """
    s = np.atleast_1d(np.asarray(eigenvalues, dtype=complex))
    wn = np.abs(s)
    with np.errstate(divide="ignore", invalid="ignore"):
        zeta = np.where(wn > 0, -s.real / wn, np.nan)
    return wn, zeta


def participation_factors(A) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eigenvalues, right eigenvectors and participation factors of ``A``.

    The participation factor of state k in mode i is ``|l_ik r_ki|`` with ``L = V^-1`` (left eigenvectors as rows),
    normalised so each mode's factors sum to one. Unlike eigenvector magnitudes it does not depend on the units of
    the states, so ``ft/s`` and ``rad`` states can be compared.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [1/s in the model's consistent units].

    Returns
    -------
    eigenvalues : ndarray, shape (n,)
        Eigenvalues [1/s], complex.
    V : ndarray, shape (n, n)
        Right eigenvectors (columns).
    P : ndarray, shape (n, n)
        ``P[k, i]``: participation of state k in mode i.
    """
    lam, V, P, _ = eigen_analysis(A)
    return lam, V, P


def eigen_analysis(A) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Eigenvalues, right eigenvectors, participation factors (as :func:`participation_factors`) and the
    condition number of each eigenvalue.

    The condition number is ``||l_i|| ||r_i|| / |l_i r_i|`` [-] (1 for a normal matrix, infinite for a defective
    eigenvalue). When the eigenvector matrix is singular or nearly so (a defective ``A``: a Jordan block), the left
    eigenvectors come from LAPACK directly instead of ``V^-1``, and the participation factors
    ``|l_ik r_ki| / sum_k |l_ik r_ki|`` stay defined (they are then uncertain: see :data:`DEFECTIVE_CONDITION`).

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [1/s in the model's consistent units], finite.

    Returns
    -------
    eigenvalues : ndarray, shape (n,)
        Eigenvalues [1/s], complex.
    V : ndarray, shape (n, n)
        Right eigenvectors (columns).
    P : ndarray, shape (n, n)
        ``P[k, i]``: participation of state k in mode i [-]; each column sums to one.
    condition : ndarray, shape (n,)
        Condition number of each eigenvalue [-].

    Raises
    ------
    ValueError
        When ``A`` is not square or has a non-finite entry.
    """
    A = np.asarray(A, dtype=float)
    if A.ndim != 2 or A.shape[0] != A.shape[1]:
        raise ValueError(f"A must be square, got shape {A.shape}")
    if not np.all(np.isfinite(A)):
        raise ValueError("A has non-finite entries")
    lam, V = np.linalg.eig(A)
    L = None
    if np.linalg.cond(V) < 1.0 / np.finfo(float).eps:
        try:
            L = np.linalg.inv(V)
        except np.linalg.LinAlgError:
            L = None
    if L is not None:
        P = np.abs(L.T * V)
        cond = np.linalg.norm(L, axis=1) * np.linalg.norm(V, axis=0)
    else:
        import scipy.linalg

        lam, vl, V = scipy.linalg.eig(A, left=True, right=True)
        W = np.abs(vl.conj() * V)  # |l_ik r_ki| up to the (vanishing) normalisation l_i r_i
        with np.errstate(divide="ignore"):
            cond = 1.0 / np.abs(np.sum(vl.conj() * V, axis=0))
        P = W
    tot = P.sum(axis=0, keepdims=True)
    P = np.where(tot > 0, P / np.where(tot > 0, tot, 1.0), 1.0 / len(lam))
    return lam, V, P, cond


@dataclass
class Mode:
    """One mode: a real eigenvalue or a complex-conjugate pair (stored with the positive imaginary part).

    Attributes
    ----------
    eigenvalue : complex
        s [rad/s] (the member of a pair with Im > 0).
    wn : float
        Natural frequency [rad/s].
    zeta : float
        Damping ratio [-].
    time_constant : float
        ``-1/s`` for a real mode [s] (negative when unstable); nan for a pair.
    period : float
        Damped period ``2 pi / Im(s)`` [s]; nan for a real mode.
    t_half_or_double : float
        Time to half (stable) or double (unstable) amplitude, ``ln 2 / |Re(s)|`` [s].
    stable : bool
        ``Re(s) < 0`` and not neutral (asymptotically stable).
    name : str
        Name found from the participation factors (see :data:`SIGNATURES`).
    participation : dict
        Participation of each state [-] (sums to 1).
    neutral : bool
        The real part is zero within the accuracy of the computed eigenvalue (``|Re(s)| <= 100 eps ||A||_F
        min(condition, 1/sqrt(eps))``): neutrally stable, neither halving nor doubling (``t_half_or_double`` and a
        real mode's ``time_constant`` are nan).
    condition : float
        Condition number of the eigenvalue [-] (see :func:`eigen_analysis`).
    uncertain : bool
        ``condition >= DEFECTIVE_CONDITION``: a defective or nearly defective eigenvalue; its participation
        factors and its name are uncertain.
    alias : str
        What the source chapter calls the mode in its regime (``phugoid`` for the hover pitch-surge oscillation,
        which Sect. 3.5 names by analogy with forward flight), or ``""``.
    alias_source : str
        Where the source names it so (``Sect. 3.5, by analogy with forward flight``), or ``""``.
    """

    eigenvalue: complex
    wn: float
    zeta: float
    time_constant: float
    period: float
    t_half_or_double: float
    stable: bool
    name: str
    participation: dict = field(repr=False)
    neutral: bool = False
    condition: float = 1.0
    uncertain: bool = False
    alias: str = ""
    alias_source: str = ""

    @property
    def label(self) -> str:
        """The name, with the source's name beside it when the source names the mode otherwise
        (``pitch-surge oscillation ("phugoid" in Sect. 3.5, by analogy with forward flight)``)."""
        return f'{self.name} ("{self.alias}" in {self.alias_source})' if self.alias else self.name

    @property
    def states(self) -> list:
        """The states that carry the mode (:func:`carriers`), largest participation first."""
        return carriers(self.participation)

    def to_record(self) -> dict:
        """The mode as plain data (``rotorstab review --json``).

        Returns
        -------
        dict
            ``name``, ``eigenvalue`` ``[re, im]`` [1/s], ``zeta`` [-] (None where undefined), ``wn`` [rad/s],
            carrying ``states`` and the source's ``alias``.
        """
        num = (lambda x: None if x != x else float(x))
        return {"name": self.name, "eigenvalue": [float(self.eigenvalue.real), float(self.eigenvalue.imag)],
                "zeta": num(self.zeta), "wn": num(self.wn), "states": self.states, "alias": self.alias}

    @property
    def stability(self) -> str:
        """``stable, halves``, ``unstable, doubles`` or ``neutrally stable`` (a zero real part)."""
        if self.neutral:
            return "neutrally stable"
        return "stable, halves" if self.stable else "unstable, doubles"

    @property
    def oscillatory(self) -> bool:
        return abs(self.eigenvalue.imag) > 0

    @property
    def eigenvalues(self) -> np.ndarray:
        """Both members of a pair, or the single real eigenvalue."""
        s = self.eigenvalue
        return np.array([s, s.conjugate()]) if self.oscillatory else np.array([s])

    def dominant(self, k: int = 2) -> list:
        """The ``k`` states with the largest participation.

        Parameters
        ----------
        k : int
            How many states.

        Returns
        -------
        list of str
            State names, largest participation first.
        """
        return [s for s, _ in sorted(self.participation.items(), key=lambda kv: -kv[1])[:k]]


@dataclass
class ModeTable:
    """The modes of a linear model, fastest-decaying last, with names from their eigenvectors.

    Indexing by a mode name (``table["heave"]``) gives that :class:`Mode`, or the mode that has it as alias
    (``table["phugoid"]`` at hover is the pitch-surge oscillation); ``KeyError`` when there is none. ``name in
    table`` asks the same.

    Parameters
    ----------
    modes : list of Mode
        The modes, in the order listed (:func:`modal_analysis` sorts them by real part, least stable first).
    states : list of str
        State names of the model.
    """

    modes: list
    states: list

    def __iter__(self):
        return iter(self.modes)

    def __len__(self) -> int:
        return len(self.modes)

    def __getitem__(self, name: str) -> Mode:
        for m in self.modes:
            if m.name == name:
                return m
        for m in self.modes:
            if m.alias and m.alias == name:
                return m
        raise KeyError(f"no mode named {name!r}; modes are {[m.name for m in self.modes]}")

    def __contains__(self, name: str) -> bool:
        return any(name in (m.name, m.alias) for m in self.modes if name)

    @property
    def names(self) -> list:
        return [m.name for m in self.modes]

    @property
    def uncertain(self) -> list:
        """The modes whose eigenvalue is defective or nearly so (names and participation uncertain)."""
        return [m for m in self.modes if m.uncertain]

    @property
    def eigenvalues(self) -> np.ndarray:
        """All eigenvalues (pairs expanded)."""
        return np.concatenate([m.eigenvalues for m in self.modes])

    def rows(self) -> list[list]:
        """Table rows: name, eigenvalue, wn [rad/s], zeta [-], time constant [s], period [s], t_1/2 or t_2 [s],
        stability, dominant states.

        Returns
        -------
        list of list
            One row per mode under :attr:`COLUMNS`: the eigenvalue as text to four decimals [1/s], the numbers as
            floats, the dominant states (two) joined by commas.
        """
        out = []
        for m in self.modes:
            ev = m.eigenvalue
            ev_s = f"{ev.real:.4f} ± {ev.imag:.4f}j" if m.oscillatory else f"{ev.real:.4f}"
            out.append([m.label + (" (uncertain: defective A)" if m.uncertain else ""), ev_s, m.wn, m.zeta,
                        m.time_constant, m.period, m.t_half_or_double, m.stability, ", ".join(m.dominant())])
        return out

    COLUMNS = ["mode", "eigenvalue [1/s]", "ω_n [rad/s]", "ζ [-]", "time constant [s]", "period [s]",
               "t_½ or t_2 [s]", "stability", "dominant states"]


def _name_modes(kinds: list[bool], parts: list[dict], signatures: dict,
                stability: list[str] | None = None) -> list[str]:
    """Assign each mode a distinct name maximising participation in the names' signature states; a mode whose best
    name's states carry less than :data:`~analysis.base.config.MODE_NAME_SHARE` is named by its carriers."""
    names = list(signatures)
    score = np.full((len(kinds), len(names)), -1.0)
    for i, (osc, part) in enumerate(zip(kinds, parts)):
        for j, nm in enumerate(names):
            sig = signatures[nm]
            if sig["oscillatory"] == osc:
                score[i, j] = sum(part.get(s, 0.0) for s in dict.fromkeys(signature_states(sig)))
    out = [""] * len(kinds)
    if names:
        rows, cols = min_cost_assignment(-score)
        for i, j in zip(rows, cols):
            if score[i, j] >= MODE_NAME_SHARE:
                out[i] = names[j]
    stability = stability if stability is not None else ["stable"] * len(kinds)
    seen: dict = {}
    for i, nm in enumerate(out):
        if not nm:
            nm = carrier_name(parts[i], kinds[i], stability[i])
            seen[nm] = seen.get(nm, 0) + 1
            out[i] = nm if seen[nm] == 1 else f"{nm} #{seen[nm]}"
    return out


def extra_mode_name(part: dict, extra: Sequence[str], k: int = 2) -> str:
    """Name of a mode carried by extra (non-rigid-body) states: its ``k`` most participating extra states, and
    the rigid-body state it moves most when that one carries at least CARRIER_SHARE (0.2), e.g. ``"b1 mode (with p)"`` for a
    body-coupled flapping mode; such a mode never takes a rigid-body name (phugoid, Dutch roll ...).

    An extra state is named when it carries at least CARRIER_SHARE of the extra states' participation (the first always is).

    Parameters
    ----------
    part : dict of str to float
        Participation of each state in the mode [-].
    extra : sequence of str
        The extra states.
    k : int
        Most extra states named.

    Returns
    -------
    str
        ``"<s1>/<s2> mode"``, with `` (with <rigid state>)`` when a rigid-body state carries at least CARRIER_SHARE.
    """
    top = sorted(((part.get(s, 0.0), s) for s in extra), key=lambda t: (-t[0], t[1]))
    total = sum(v for v, _ in top)
    names = [s for v, s in top[:k] if v >= CARRIER_SHARE * total] or [top[0][1]]
    rigid = sorted(((v, s) for s, v in part.items() if s not in extra), key=lambda t: (-t[0], t[1]))
    with_ = f" (with {rigid[0][1]})" if rigid and rigid[0][0] >= CARRIER_SHARE else ""
    return "/".join(names) + " mode" + with_


def modal_analysis(A, states: Sequence[str], signatures: dict | None = None, *, flight: str | None = None,
                   imag_tol: float = 1e-9, extra: Sequence[str] | None = None,
                   extra_share: float = 1 / 3) -> ModeTable:
    """Modes of ``x' = A x``: eigenvalues, damping, time constants and names from participation factors.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [1/s in consistent units].
    states : sequence of str
        State names (e.g. ``["u", "w", "q", "theta"]``).
    signatures : dict, optional
        Mode signatures (default :data:`SIGNATURES`), restricted to those that fit the states and the regime
        (:func:`applicable`).
    flight : {"hover", "forward"}, optional
        The flight regime: names that belong to one regime (phugoid, pitch-surge oscillation ...) are given in it
        only; None (unknown) gives none of them.
    imag_tol : float
        Imaginary parts below this [rad/s] count as real.
    extra : sequence of str, optional
        States beyond the rigid-body ones (flapping, stabilizer bar, inflow, rotor speed ...). A mode whose
        participation in them exceeds ``extra_share`` [-] is named after them (:func:`extra_mode_name`) and takes
        no rigid-body name; the other modes are named from their participation in the remaining states
        (renormalised). Default: no extra states (every mode is named from ``signatures``).
    extra_share : float
        Participation in the extra states [-] above which a mode is named after them.

    Returns
    -------
    ModeTable
        Modes sorted by real part, least stable first (the fastest-decaying mode last).

    Raises
    ------
    ValueError
        When the number of state names differs from the size of ``A``, or ``A`` is not square or not finite.
    """
    lam, _, P, cond = eigen_analysis(A)
    norm_A = float(np.linalg.norm(np.asarray(A, dtype=float)))
    eps = np.finfo(float).eps
    states = list(states)
    if len(states) != len(lam):
        raise ValueError(f"{len(states)} state names for a {len(lam)}-state matrix")
    sigs = applicable(signatures or SIGNATURES, states, flight)
    picked = [i for i in range(len(lam)) if lam[i].imag > imag_tol or abs(lam[i].imag) <= imag_tol]
    kinds = [bool(lam[i].imag > imag_tol) for i in picked]
    # A pair's member with Im > 0 stands for the pair: conjugates have the same participation factors.
    parts = [{s: float(v) for s, v in zip(states, P[:, i])} for i in picked]
    neutral = [bool(abs(lam[i].real) <= 100 * eps * norm_A * min(float(cond[i]), DEFECTIVE_CONDITION))
               for i in picked]
    stability = ["neutral" if z else ("stable" if lam[i].real < 0 else "unstable") for i, z in zip(picked, neutral)]
    if extra:
        extra = [s for s in extra if s in states]
        shares = [sum(p[s] for s in extra) for p in parts]
        own = [k for k, sh in enumerate(shares) if sh > extra_share]
        rest = [k for k in range(len(parts)) if k not in own]
        rigid_parts = []
        for k in rest:
            tot = 1.0 - shares[k]
            rigid_parts.append({s: v / tot for s, v in parts[k].items() if s not in extra})
        rest_names = _name_modes([kinds[k] for k in rest], rigid_parts, sigs, [stability[k] for k in rest])
        names = [""] * len(parts)
        for k, nm in zip(rest, rest_names):
            names[k] = nm
        seen: dict = {}
        for k in own:
            nm = extra_mode_name(parts[k], extra)
            seen[nm] = seen.get(nm, 0) + 1
            names[k] = nm if seen[nm] == 1 else f"{nm} #{seen[nm]}"
    else:
        names = _name_modes(kinds, parts, sigs, stability)
    modes = []
    for i, osc, part, nm, neutral in zip(picked, kinds, parts, names, neutral):
        s = complex(lam[i].real, lam[i].imag if osc else 0.0)
        wn, zeta = damp([s])
        sigma = s.real
        kappa = float(cond[i])
        modes.append(Mode(
            eigenvalue=s, wn=float(wn[0]), zeta=float(zeta[0]),
            time_constant=float(-1.0 / sigma) if (not osc and not neutral) else float("nan"),
            period=float(2 * np.pi / s.imag) if osc else float("nan"),
            t_half_or_double=float(np.log(2) / abs(sigma)) if not neutral else float("nan"),
            stable=bool(sigma < 0 and not neutral), name=nm, participation=part, neutral=neutral,
            condition=kappa, uncertain=bool(kappa >= DEFECTIVE_CONDITION),
            alias=sigs.get(nm, {}).get("alias", ""), alias_source=sigs.get(nm, {}).get("alias_source", "")))
    modes.sort(key=lambda m: m.eigenvalue.real, reverse=True)
    return ModeTable(modes=modes, states=states)


def track_eigenvalues(matrices: Iterable) -> np.ndarray:
    """Eigenvalues of a sequence of matrices, tracked continuously along the sequence.

    Each step's eigenvalues are matched to the previous step's by minimum total distance (Hungarian assignment),
    so column j follows one root across a parameter sweep instead of being re-sorted at every step.

    Parameters
    ----------
    matrices : iterable of array_like, each (n, n)
        State matrices along the sweep [1/s in the model's consistent units].

    Returns
    -------
    ndarray, shape (n_steps, n), complex
        Eigenvalues [1/s]: row k those of the k-th matrix; the first row sorted by real, then imaginary part.
    """

    out = []
    for M in matrices:
        lam = np.linalg.eigvals(np.asarray(M, dtype=float))
        if out:
            prev = out[-1]
            cost = np.abs(prev[:, None] - lam[None, :])
            _, cols = min_cost_assignment(cost)
            lam = lam[cols]
        else:
            lam = lam[np.lexsort((lam.imag, lam.real))]
        out.append(lam)
    return np.array(out)


def match_modes(reduced, full, rigid_states: Sequence[str] = RIGID_BODY_STATES) -> list[tuple[int, int, float]]:
    """Pair each mode of a reduced model with the mode of the full model that has the most similar participation
    in the rigid-body states (Hungarian assignment on the overlap ``sum_k min(P_red,k, P_full,k)``, with the full
    mode's participation renormalised over the rigid-body states, less 0.5 where one mode is oscillatory and the
    other real).

    Parameters
    ----------
    reduced, full : analysis.numerics.modes.ModeTable
        The modes of the reduced and the full model.
    rigid_states : sequence of str
        The states whose participation is compared.

    Returns
    -------
    list of (index in reduced, index in full, overlap [-])
        Overlap 1 means the same distribution of participation over the rigid-body states.
    """
    def vec(m):
        p = np.array([m.participation.get(s, 0.0) for s in rigid_states])
        return p / p.sum() if p.sum() > 0 else p

    R = [vec(m) for m in reduced]
    F = [vec(m) for m in full]
    score = np.array([[np.minimum(r, f).sum() - 0.5 * (mr.oscillatory != mf.oscillatory) for f, mf in
                       zip(F, full)] for r, mr in zip(R, reduced)])
    rows, cols = min_cost_assignment(-score)
    return [(int(i), int(j), float(np.minimum(R[i], F[j]).sum())) for i, j in zip(rows, cols)]


def mac(u: np.ndarray, v: np.ndarray) -> float:
    """Modal assurance criterion of two mode shapes: ``|u^H v|^2 / (|u|^2 |v|^2)``.

    Parameters
    ----------
    u, v : ndarray
        Two eigenvectors (complex), on the same states [state units].

    Returns
    -------
    float
        In [0, 1] [-]: 1 for the same shape, 0 for orthogonal shapes or a zero vector.
    """
    nu, nv = np.vdot(u, u).real, np.vdot(v, v).real
    return float(abs(np.vdot(u, v)) ** 2 / (nu * nv)) if nu > 0 and nv > 0 else 0.0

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

from analysis.base.states import RIGID_BODY_STATES

__all__ = ["SIGNATURES", "SWAY_SIGNATURE", "REVIEW_SIGNATURES", "DEFECTIVE_CONDITION", "Mode", "ModeTable", "damp", "participation_factors",
           "eigen_analysis", "modal_analysis", "extra_mode_name", "track_eigenvalues", "match_modes", "mac", "min_cost_assignment"]

#: Condition number of an eigenvalue [-] (``1 / |l^H r|`` with unit left and right eigenvectors) from which it is
#: read as defective or nearly so: 1/sqrt(eps), about 6.7e7. There the first-order error bound of the computed
#: eigenvalue, condition x eps x ||A||, reaches sqrt(eps) ||A||, the split that rounding gives an exact 2x2 Jordan
#: block: in double precision the eigenvalue cannot be told from a defective one, its eigenvector is not
#: independent of its neighbours', and participation factors and the mode name drawn from them are uncertain.
#: (The project's models have condition numbers below 1e3.)
DEFECTIVE_CONDITION = 1.0 / np.sqrt(np.finfo(float).eps)

#: Mode signatures used to name modes from their eigenvectors: for each name, whether the mode is oscillatory and
#: the states whose participation characterises it (state names as in eq. 3.8). A mode gets the name whose states
#: carry the largest share of its participation, among names of its kind (real or oscillatory).
SIGNATURES = {
    "heave": {"oscillatory": False, "states": ("w",)},
    "pitch": {"oscillatory": False, "states": ("q",)},
    "phugoid": {"oscillatory": True, "states": ("u", "theta")},
    "roll/pitch oscillation": {"oscillatory": True, "states": ("p", "q")},
    "roll": {"oscillatory": False, "states": ("p",)},
    "yaw": {"oscillatory": False, "states": ("r",)},
    "spiral": {"oscillatory": False, "states": ("phi", "psi")},
    "Dutch roll": {"oscillatory": True, "states": ("v", "r")},
}
#: A real mode carried by the side velocity alone: the sway subsidence of a hover model.
SWAY_SIGNATURE = {"sway": {"oscillatory": False, "states": ("v",)}}
#: Mode signatures of the generic review: :data:`SIGNATURES` with the sway subsidence.
REVIEW_SIGNATURES = {**SIGNATURES, **SWAY_SIGNATURE}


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

    Indexing by a mode name (``table["phugoid"]``) gives that :class:`Mode` (``KeyError`` when there is none).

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
        raise KeyError(f"no mode named {name!r}; modes are {[m.name for m in self.modes]}")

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
            out.append([m.name + (" (uncertain: defective A)" if m.uncertain else ""), ev_s, m.wn, m.zeta,
                        m.time_constant, m.period, m.t_half_or_double, m.stability, ", ".join(m.dominant())])
        return out

    COLUMNS = ["mode", "eigenvalue [1/s]", "ω_n [rad/s]", "ζ [-]", "time constant [s]", "period [s]",
               "t_½ or t_2 [s]", "stability", "dominant states"]


def _name_modes(kinds: list[bool], parts: list[dict], signatures: dict) -> list[str]:
    """Assign each mode a distinct name maximising participation in the names' signature states."""
    names = list(signatures)
    score = np.full((len(kinds), len(names)), -1.0)
    for i, (osc, part) in enumerate(zip(kinds, parts)):
        for j, nm in enumerate(names):
            sig = signatures[nm]
            if sig["oscillatory"] == osc and any(s in part for s in sig["states"]):
                score[i, j] = sum(part.get(s, 0.0) for s in sig["states"])
    rows, cols = min_cost_assignment(-score)
    out = ["unnamed"] * len(kinds)
    for i, j in zip(rows, cols):
        if score[i, j] > 0:
            out[i] = names[j]
    return out


def extra_mode_name(part: dict, extra: Sequence[str], k: int = 2) -> str:
    """Name of a mode carried by extra (non-rigid-body) states: its ``k`` most participating extra states, and
    the rigid-body state it moves most when that one carries at least 0.2, e.g. ``"b1 mode (with p)"`` for a
    body-coupled flapping mode; such a mode never takes a rigid-body name (phugoid, Dutch roll ...).

    An extra state is named when it carries at least 0.2 of the extra states' participation (the first always is).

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
        ``"<s1>/<s2> mode"``, with `` (with <rigid state>)`` when a rigid-body state carries at least 0.2.
    """
    top = sorted(((part.get(s, 0.0), s) for s in extra), key=lambda t: (-t[0], t[1]))
    total = sum(v for v, _ in top)
    names = [s for v, s in top[:k] if v >= 0.2 * total] or [top[0][1]]
    rigid = sorted(((v, s) for s, v in part.items() if s not in extra), key=lambda t: (-t[0], t[1]))
    with_ = f" (with {rigid[0][1]})" if rigid and rigid[0][0] >= 0.2 else ""
    return "/".join(names) + " mode" + with_


def modal_analysis(A, states: Sequence[str], signatures: dict | None = None, *, imag_tol: float = 1e-9,
                   extra: Sequence[str] | None = None, extra_share: float = 1 / 3) -> ModeTable:
    """Modes of ``x' = A x``: eigenvalues, damping, time constants and names from participation factors.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [1/s in consistent units].
    states : sequence of str
        State names (e.g. ``["u", "w", "q", "theta"]``).
    signatures : dict, optional
        Mode signatures (default :data:`SIGNATURES`), restricted to those involving the given states.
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
    sigs = {k: v for k, v in (signatures or SIGNATURES).items() if any(s in states for s in v["states"])}
    picked = [i for i in range(len(lam)) if lam[i].imag > imag_tol or abs(lam[i].imag) <= imag_tol]
    kinds = [bool(lam[i].imag > imag_tol) for i in picked]
    # A pair's member with Im > 0 stands for the pair: conjugates have the same participation factors.
    parts = [{s: float(v) for s, v in zip(states, P[:, i])} for i in picked]
    if extra:
        extra = [s for s in extra if s in states]
        shares = [sum(p[s] for s in extra) for p in parts]
        own = [k for k, sh in enumerate(shares) if sh > extra_share]
        rest = [k for k in range(len(parts)) if k not in own]
        rigid_parts = []
        for k in rest:
            tot = 1.0 - shares[k]
            rigid_parts.append({s: v / tot for s, v in parts[k].items() if s not in extra})
        rest_names = _name_modes([kinds[k] for k in rest], rigid_parts, sigs)
        names = [""] * len(parts)
        for k, nm in zip(rest, rest_names):
            names[k] = nm
        seen: dict = {}
        for k in own:
            nm = extra_mode_name(parts[k], extra)
            seen[nm] = seen.get(nm, 0) + 1
            names[k] = nm if seen[nm] == 1 else f"{nm} #{seen[nm]}"
    else:
        names = _name_modes(kinds, parts, sigs)
    modes = []
    for i, osc, part, nm in zip(picked, kinds, parts, names):
        s = complex(lam[i].real, lam[i].imag if osc else 0.0)
        wn, zeta = damp([s])
        sigma = s.real
        kappa = float(cond[i])
        neutral = bool(abs(sigma) <= 100 * eps * norm_A * min(kappa, DEFECTIVE_CONDITION))
        modes.append(Mode(
            eigenvalue=s, wn=float(wn[0]), zeta=float(zeta[0]),
            time_constant=float(-1.0 / sigma) if (not osc and not neutral) else float("nan"),
            period=float(2 * np.pi / s.imag) if osc else float("nan"),
            t_half_or_double=float(np.log(2) / abs(sigma)) if not neutral else float("nan"),
            stable=bool(sigma < 0 and not neutral), name=nm, participation=part, neutral=neutral,
            condition=kappa, uncertain=bool(kappa >= DEFECTIVE_CONDITION)))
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


def min_cost_assignment(cost) -> tuple[np.ndarray, np.ndarray]:
    """The pairing of rows and columns of ``cost`` with the least total (Hungarian assignment): every mode pairing
    of the package (names to modes, eigenvalues along a sweep, reduced to full modes, modes across a model set).

    Parameters
    ----------
    cost : array_like, shape (m, n)
        Cost of each pairing [-].

    Returns
    -------
    rows, cols : ndarray of int
        ``min(m, n)`` pairs ``(rows[k], cols[k])``, rows ascending.
    """
    from scipy.optimize import linear_sum_assignment  # lazily: scipy.optimize takes 0.3 s to import

    return linear_sum_assignment(cost)

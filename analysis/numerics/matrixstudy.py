"""Small numerical studies of a state matrix: an entry replaced, eigenvalues sorted, tracked and named, elasticities."""

from __future__ import annotations

from typing import Callable, Sequence

import numpy as np
from scipy.optimize import brentq

from analysis.numerics.modes import modal_analysis, participation_factors

__all__ = ["with_entries", "stacked", "sort_eigenvalues", "eigenvalue_elasticity", "closest_to_axis",
           "column_of", "name_branches", "slow_pair_split", "slow_roots_meet", "mode_real_part",
           "neutral_entry"]


def with_entries(A, entries: dict) -> np.ndarray:
    """A copy of a matrix with some entries replaced.

    Parameters
    ----------
    A : array_like
        The matrix [unit of each entry].
    entries : dict
        ``{(i, j): value}``, 0-based positions and their new values [unit of the entry].

    Returns
    -------
    numpy.ndarray
        The copy with the entries replaced.
    """
    M = np.array(A, dtype=float, copy=True)
    for (i, j), v in entries.items():
        M[i, j] = v
    return M


def stacked(f: Callable, n: int) -> Callable:
    """A function ``f(x, u)`` as a function of the stacked vector ``z = (x, u)``.

    Parameters
    ----------
    f : callable
        ``f(x, u)``, e.g. the state derivative of a model [unit of its value].
    n : int
        Length of ``x``, the first part of ``z`` [-].

    Returns
    -------
    callable
        ``g(z) = f(z[:n], z[n:])``.
    """
    def g(z):
        return f(z[:n], z[n:])
    return g


def sort_eigenvalues(eigenvalues) -> np.ndarray:
    """Eigenvalues sorted by real part, then by imaginary part.

    Parameters
    ----------
    eigenvalues : array_like
        Complex eigenvalues [1/s].

    Returns
    -------
    numpy.ndarray
        The same values, sorted [1/s].
    """
    e = np.asarray(eigenvalues)
    return e[np.lexsort((e.imag, e.real))]


def eigenvalue_elasticity(A, i: int, j: int) -> float:
    """First-order eigenvalue elasticity of entry (i, j): ``max_k |a_ij dlambda_k/da_ij| / |lambda_k|``.

    ``dlambda_k/da_ij = l_ki r_jk`` from the left and right eigenvectors (``l_k r_k = 1``).

    Parameters
    ----------
    A : array_like
        State matrix [unit of each entry].
    i, j : int
        0-based row and column of the entry [-].

    Returns
    -------
    float
        The largest relative eigenvalue change the entry causes, to first order [-].
    """
    A = np.asarray(A)
    lam, Vr, _ = participation_factors(A)
    Lft = np.linalg.inv(Vr)
    sens = Lft[:, i] * Vr[j, :]
    return float(np.max(np.abs(A[i, j] * sens) / np.abs(lam)))


def closest_to_axis(modes):
    """The mode whose eigenvalue is closest to the imaginary axis.

    Parameters
    ----------
    modes : iterable of analysis.numerics.modes.Mode
        The modes (a ``ModeTable`` or a list).

    Returns
    -------
    analysis.numerics.modes.Mode
        The mode of smallest ``|Re(lambda)|`` (the first such, in the given order).
    """
    return min(modes, key=_abs_real)


def _abs_real(mode) -> float:
    return abs(mode.eigenvalue.real)


def column_of(tracks, k: int, s: complex) -> int:
    """Column of tracked eigenvalues that holds eigenvalue ``s`` at step ``k``.

    Parameters
    ----------
    tracks : numpy.ndarray
        Eigenvalues tracked along a sweep, one row per step (:func:`analysis.numerics.modes.track_eigenvalues`) [1/s].
    k : int
        Step of the sweep [-].
    s : complex
        The eigenvalue looked for [1/s].

    Returns
    -------
    int
        Column index of the nearest tracked eigenvalue [-].
    """
    return int(np.argmin(np.abs(tracks[k] - s)))


def name_branches(tracks, matrices: Sequence, states: Sequence[str], signatures: dict | None = None,
                  flights: Sequence | None = None) -> list[str]:
    """Names of tracked eigenvalue branches: each takes the mode name it has at most steps.

    At each step the branch's eigenvalue is matched to the nearest mode (or its conjugate) of
    :func:`analysis.numerics.modes.modal_analysis` at that step; the most frequent name wins (ties: the set order).

    Parameters
    ----------
    tracks : numpy.ndarray
        Eigenvalues tracked along the sweep, one row per step [1/s].
    matrices : sequence of array_like
        The state matrix at each step [unit of each entry].
    states : sequence of str
        State names [-].
    signatures : dict, optional
        Mode signatures passed to ``modal_analysis``.
    flights : sequence of {"hover", "forward"}, optional
        The flight regime at each step (a sweep from hover names the hover step's modes by their hover names);
        default: not known at any step.

    Returns
    -------
    list of str
        One name per column of ``tracks``.
    """
    flights = list(flights) if flights is not None else [None] * len(matrices)
    tables = [modal_analysis(A, states, signatures, flight=f) for A, f in zip(matrices, flights)]
    names = []
    for k in range(tracks.shape[1]):
        votes = []
        for s_i, mt in enumerate(tables):
            ev = tracks[s_i, k]
            best = min(mt.modes, key=lambda md: min(abs(md.eigenvalue - ev), abs(md.eigenvalue.conjugate() - ev)))
            votes.append(best.name)
        names.append(max(set(votes), key=votes.count))
    return names


def slow_pair_split(A) -> float:
    """How far the two slow roots of a matrix are from meeting: > 0 once they form a complex pair.

    The eigenvalues are sorted by real part and the most negative dropped; the two left are the slow roots.

    Parameters
    ----------
    A : array_like
        State matrix with three eigenvalues [unit of each entry].

    Returns
    -------
    float
        ``|s1 - s2| - 1e-9`` if the roots are complex, else ``-|s1 - s2|`` [1/s].
    """
    ev = np.linalg.eigvals(A)
    ev = ev[np.argsort(ev.real)][1:]
    return abs(ev[0] - ev[1]) - 1e-9 if np.any(np.abs(ev.imag) > 0) else -abs(ev[0] - ev[1])


def slow_roots_meet(A, entry: tuple, lo: float, hi: float, xtol: float = 1e-14) -> float:
    """The value of one entry at which the two slow roots meet on the real axis (Brent's method).

    Parameters
    ----------
    A : array_like
        State matrix with three eigenvalues [unit of each entry].
    entry : tuple
        0-based (row, column) of the entry varied [-].
    lo, hi : float
        Bracket of the entry's value, the roots real at ``lo`` and complex at ``hi`` [unit of the entry].
    xtol : float
        Absolute tolerance of the value [unit of the entry].

    Returns
    -------
    float
        The entry's value where the roots meet [unit of the entry].
    """
    def split(x):
        return slow_pair_split(with_entries(A, {entry: x}))
    return brentq(split, lo, hi, xtol=xtol)


def mode_real_part(A, states: Sequence[str], name: str, flight: str | None = None) -> float:
    """Real part of the eigenvalue of the mode of a given name.

    Parameters
    ----------
    A : array_like
        State matrix [unit of each entry].
    states : sequence of str
        State names [-].
    name : str
        Mode name, as :func:`analysis.numerics.modes.modal_analysis` gives it.
    flight : {"hover", "forward"}, optional
        The flight regime the name belongs to (``modal_analysis``).

    Returns
    -------
    float
        ``Re(lambda)`` of that mode [1/s].
    """
    return modal_analysis(A, states, flight=flight)[name].eigenvalue.real


def neutral_entry(A, states: Sequence[str], entry: tuple, name: str, lo: float, hi: float,
                  flight: str | None = None) -> float:
    """The value of one entry at which a named mode becomes neutrally stable (Brent's method).

    Parameters
    ----------
    A : array_like
        State matrix [unit of each entry].
    states : sequence of str
        State names [-].
    entry : tuple
        0-based (row, column) of the entry varied [-].
    name : str
        Mode name [-].
    lo, hi : float
        Bracket of the entry's value, the real part changing sign between them [unit of the entry].
    flight : {"hover", "forward"}, optional
        The flight regime the name belongs to (``modal_analysis``).

    Returns
    -------
    float
        The entry's value where ``Re(lambda) = 0`` [unit of the entry].
    """
    def re(x):
        return mode_real_part(with_entries(A, {entry: x}), states, name, flight)
    return brentq(re, lo, hi)

"""Section 6: the coupling of the longitudinal and lateral blocks; controllability and observability."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.base.checks import CheckLog
from analysis.base.states import LATERAL, LONGITUDINAL
from analysis.numerics.controllability import ctrb_matrix, numerical_rank, obsv_matrix, pbh_test
from analysis.numerics.modes import track_eigenvalues
from analysis.review.inference import effective_A
from analysis.review.sections.context import Review

__all__ = ["Coupling", "coupling", "review_coupling", "review_controllability"]


@dataclass
class Coupling:
    """Eigenvalues with and without the coupling blocks A_long/lat, A_lat/long of eq. (3.9), paired by tracking
    the roots while the coupling is removed gradually.

    Attributes
    ----------
    coupled, decoupled : ndarray of complex
        The roots with the coupling and without it, paired [1/s].
    shift : ndarray
        ``|decoupled - coupled| / |coupled|`` per root [-].
    """

    coupled: np.ndarray
    decoupled: np.ndarray
    shift: np.ndarray

    @property
    def max_shift(self) -> float:
        return float(self.shift.max())

    def order(self) -> np.ndarray:
        """Indices of the roots by increasing real part of the coupled root (fastest decay first).

        Returns
        -------
        ndarray of int
        """
        return np.argsort(self.coupled.real)

    def rows(self) -> list[list]:
        """Rows for ``display.table``, in :meth:`Coupling.order`: coupled and decoupled root [1/s], relative change [-].

        Returns
        -------
        list of list
        """
        return [[self.coupled[k], self.decoupled[k], self.shift[k]] for k in self.order()]


def coupling(A, states: Sequence[str], steps: int = 201) -> Coupling:
    """Remove the coupling blocks of eq. (3.9) (rigid-body longitudinal rows x lateral columns and vice versa;
    extra states keep all their entries) along ``A_diag + (1 - t)(A - A_diag)``, tracking the roots.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [the model's units].
    states : sequence of str
        State names.
    steps : int
        Values of t from 0 to 1.

    Returns
    -------
    Coupling
        Relative change ``|lambda_decoupled - lambda| / |lambda|`` [-] of every root.
    """
    A = np.asarray(A, float)
    states = list(states)
    lon = [k for k, s in enumerate(states) if s in LONGITUDINAL]
    lat = [k for k, s in enumerate(states) if s in LATERAL]
    A_diag = A.copy()
    A_diag[np.ix_(lon, lat)] = 0.0
    A_diag[np.ix_(lat, lon)] = 0.0
    h = track_eigenvalues(A_diag + (1 - t) * (A - A_diag) for t in np.linspace(0.0, 1.0, steps))
    lam_c, lam_d = h[0], h[-1]
    return Coupling(coupled=lam_c, decoupled=lam_d, shift=np.abs(lam_d - lam_c) / np.maximum(np.abs(lam_c), 1e-300))


def review_coupling(rv: Review, log: CheckLog) -> Coupling | None:
    """Coupling of the eq. (3.9) blocks, when both longitudinal and lateral states are present (no verdict: the
    review reports how much the blocks matter; the tracked end points are checked against a direct eigensolve).

    Parameters
    ----------
    rv : Review
        The review after :func:`review_trim` and :func:`review_structure`; ``coupling`` is set.
    log : CheckLog
        Where the end-point check goes.

    Returns
    -------
    Coupling or None
        None without both longitudinal and lateral states.
    """
    m = rv.model
    st = rv.structure
    if not (st.longitudinal and st.lateral):
        return None
    Aeff = effective_A(m, rv.trim)
    c = coupling(Aeff, m.states)
    rv.coupling = c
    lon = [k for k, s in enumerate(m.states) if s in LONGITUDINAL]
    lat = [k for k, s in enumerate(m.states) if s in LATERAL]
    A_diag = Aeff.copy()
    A_diag[np.ix_(lon, lat)] = 0.0
    A_diag[np.ix_(lat, lon)] = 0.0
    direct = np.sort_complex(np.linalg.eigvals(A_diag))
    log.compare("coupling.tracked_endpoint", "decoupled roots reached by tracking vs eigenvalues of the "
              "block-diagonal matrix [1/s]", np.sort_complex(c.decoupled), direct, source="eq. (3.9)",
              unit="1/s", rtol=1e-8, atol=1e-10, unordered=True)
    return c


def review_controllability(rv: Review, log: CheckLog) -> dict:
    """Rank of the controllability (observability) matrix by SVD and the PBH test, when B (C) is given.

    No verdict of its own: the rank of the controllability matrix of a stiff model (fast rotor modes beside a
    slow phugoid) is numerically unreliable (its singular values span many decades), and the PBH test, mode by
    mode, is the one to trust. A file's published claims (kinds ``controllable``, ``observable``) are asserted
    with the PBH test in :func:`review_published`.

    Parameters
    ----------
    rv : Review
        The review after :func:`review_trim`; ``controllability`` is set (when B or C is given).
    log : CheckLog
        Unused: the section records no check.

    Returns
    -------
    dict
        ``"pbh"`` (:class:`analysis.numerics.controllability.PBHResult`) and ``"controllability"``/``"observability"``
        (:class:`analysis.numerics.controllability.RankResult` of the row-equilibrated matrix); ``"not_formed"``
        ``{name: why}`` for a matrix whose powers of A overflow (a large model); empty without B and C.
    """

    m = rv.model
    out = {}
    B = m.B if m.B.size else None
    C = m.C if m.C is not None and m.C.size else None
    if B is None and C is None:
        return out
    A = effective_A(m, rv.trim)
    pbh = pbh_test(A, B, C, states=m.states)
    out["pbh"] = pbh
    with np.errstate(over="ignore", invalid="ignore"):  # A^(n-1) of a large model: judged below, not warned
        matrices = (("controllability", ctrb_matrix(A, B) if B is not None else None),
                    ("observability", obsv_matrix(A, C) if C is not None else None))
    for name, M in matrices:
        if M is None:
            continue
        if not np.isfinite(M).all():  # the powers of A overflow double precision: no rank to compute
            big = float(np.max(np.abs(np.linalg.eigvals(A))))
            out.setdefault("not_formed", {})[name] = (
                f"not formed: A^{len(m.states) - 1} overflows double precision ({len(m.states)} states, the "
                f"largest |eigenvalue| {big:.3g} 1/s); the PBH test below decides")
            continue
        out[name] = numerical_rank(M, equilibrate="rows")

    rv.controllability = out
    return out

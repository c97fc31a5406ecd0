"""Quasi-static (Schur-complement) elimination of states from a linear model."""

from __future__ import annotations

from typing import Sequence

import numpy as np

__all__ = ["eliminate_states"]


def eliminate_states(A, keep: Sequence[int], drop: Sequence[int], B=None):
    """The states ``drop`` eliminated by setting their derivatives to zero (a quasi-static reduction).

    ``0 = A21 x + A22 z + B2 u`` gives ``z = -A22^-1 (A21 x + B2 u)``, so ``A_red = A11 - A12 A22^-1 A21`` and
    ``B_red = B1 - A12 A22^-1 B2`` (subscript 1 the kept states, 2 the eliminated ones).

    Parameters
    ----------
    A : ndarray, shape (n, n)
        State matrix [1/s in the model's consistent units].
    keep, drop : sequence of int
        Indices of the kept and of the eliminated states (disjoint; together every state).
    B : ndarray, shape (n, m), optional
        Input matrix [state unit/s per input unit].

    Returns
    -------
    ndarray or (ndarray, ndarray)
        ``A_red`` (len(keep) x len(keep)), with ``B_red`` when ``B`` is given.

    Raises
    ------
    numpy.linalg.LinAlgError
        When ``A22`` is singular.
    """
    A = np.asarray(A)
    A12, A22 = A[np.ix_(keep, drop)], A[np.ix_(drop, drop)]
    Ar = A[np.ix_(keep, keep)] - A12 @ np.linalg.solve(A22, A[np.ix_(drop, keep)])
    if B is None:
        return Ar
    return Ar, B[keep] - A12 @ np.linalg.solve(A22, B[drop])

"""The least-cost pairing of rows and columns of a small cost matrix (Hungarian assignment), without SciPy.

Every pairing of the package goes through it: mode names to modes, eigenvalues along a sweep, reduced to full
modes, modes across a model set, and regression's set-like comparisons. SciPy's ``linear_sum_assignment`` gives the
same optimum, but importing ``scipy.optimize`` takes about 1 s, which was most of a review's time at the terminal;
the matrices here are at most a few tens of rows, where an O(n^2 m) Python loop takes 0.1 ms (8 x 8) to 0.4 ms
(20 x 20).

References
----------
.. [1] H. W. Kuhn, "The Hungarian method for the assignment problem", Naval Research Logistics Quarterly 2 (1955)
   83-97; the shortest augmenting path form with row and column potentials (R. Jonker and A. Volgenant,
   Computing 38 (1987) 325-340).
"""

from __future__ import annotations

import numpy as np

__all__ = ["min_cost_assignment"]


def min_cost_assignment(cost) -> tuple[np.ndarray, np.ndarray]:
    """The pairing of rows and columns of ``cost`` with the least total (Hungarian assignment).

    Parameters
    ----------
    cost : array_like, shape (m, n)
        Cost of each pairing [-], finite.

    Returns
    -------
    rows, cols : ndarray of int
        ``min(m, n)`` pairs ``(rows[k], cols[k])``, rows ascending (as SciPy's ``linear_sum_assignment``).

    Raises
    ------
    ValueError
        When ``cost`` is not two-dimensional or has a non-finite entry.
    """
    C = np.asarray(cost, dtype=float)
    if C.ndim != 2:
        raise ValueError(f"cost must be a 2-d array, got shape {C.shape}")
    if not np.all(np.isfinite(C)):
        raise ValueError("cost has non-finite entries")
    transposed = C.shape[0] > C.shape[1]
    if transposed:
        C = C.T
    n, m = C.shape  # n <= m: every row gets a column
    if n == 0:
        empty = np.zeros(0, dtype=int)
        return empty, empty
    # shortest augmenting paths with potentials u (rows), v (columns), column 0 the virtual start; plain Python
    # lists: on matrices this small they are ten times faster than NumPy's per-call overhead
    rows_c = C.tolist()
    inf = float("inf")
    u, v = [0.0] * (n + 1), [0.0] * (m + 1)
    p = [0] * (m + 1)  # p[j]: the row assigned to column j (0: none)
    way = [0] * (m + 1)
    for i in range(1, n + 1):
        p[0] = i
        j0 = 0
        minv = [inf] * (m + 1)
        used = [False] * (m + 1)
        while True:
            used[j0] = True
            i0 = p[j0]
            row, ui = rows_c[i0 - 1], u[i0]
            delta, j1 = inf, 0
            for j in range(1, m + 1):
                if not used[j]:
                    cur = row[j - 1] - ui - v[j]
                    if cur < minv[j]:
                        minv[j], way[j] = cur, j0
                    if minv[j] < delta:
                        delta, j1 = minv[j], j
            for j in range(m + 1):
                if used[j]:
                    u[p[j]] += delta
                    v[j] -= delta
                else:
                    minv[j] -= delta
            j0 = j1
            if p[j0] == 0:
                break
        while True:
            j1 = way[j0]
            p[j0] = p[j1]
            j0 = j1
            if j0 == 0:
                break
    cols_of_row = np.empty(n, dtype=int)
    for j in range(1, m + 1):
        if p[j]:
            cols_of_row[p[j] - 1] = j - 1
    rows = np.arange(n)
    if transposed:
        order = np.argsort(cols_of_row)
        return cols_of_row[order], rows[order]
    return rows, cols_of_row

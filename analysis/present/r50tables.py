"""The R50 hover chapter's tables: eigenvalue elasticities, characteristic polynomials, pitch-damping cases."""

from __future__ import annotations

from typing import Mapping, Sequence

__all__ = ["ELASTICITY_COLUMNS", "POLYNOMIAL_COLUMNS", "DAMPING_COLUMNS", "BANDWIDTH_COLUMNS", "elasticity_rows",
           "polynomial_rows", "damping_rows", "bandwidth_rows"]

#: Headers of :func:`elasticity_rows`.
ELASTICITY_COLUMNS = ["derivative", "entry", "value [unit of row/col]", "eigenvalue elasticity [-]", "text"]

#: Headers of :func:`polynomial_rows` (a cubic's coefficients below the leading one).
POLYNOMIAL_COLUMNS = ["from", "s² coefficient [1/s]", "s coefficient [1/s²]", "constant [1/s³]"]

#: Headers of :func:`bandwidth_rows`.
BANDWIDTH_COLUMNS = ["quantity", "value", "unit"]

#: Headers of :func:`damping_rows`.
DAMPING_COLUMNS = ["case", "Mq/Iyy [1/s]", "phugoid eigenvalue [1/s]", "phugoid ζ [-]", "pitch root [1/s]"]


def elasticity_rows(A, entries: Mapping[str, tuple], elasticity: Mapping[str, float],
                    claimed: Sequence[str]) -> list[list]:
    """Each derivative's entry of the state matrix, its value and eigenvalue elasticity, and whether the text calls
    it weak.

    Parameters
    ----------
    A : ndarray
        The state matrix [unit of row/col].
    entries : mapping
        Derivative name -> ``(row, column)`` index of its entry (0-based), in row order.
    elasticity : mapping
        Derivative name -> ``max_k abs(a_ij dlambda_k/da_ij) / abs(lambda_k)`` [-]
        (:func:`analysis.numerics.matrixstudy.eigenvalue_elasticity`).
    claimed : sequence of str
        The derivatives the text calls weak.

    Returns
    -------
    list of list
        Under :data:`ELASTICITY_COLUMNS`: name, ``"(i,j)"`` (1-based), value, elasticity, ``"weak (text)"`` or ``""``.
    """
    return [[name, f"({i + 1},{j + 1})", A[i, j], elasticity[name], "weak (text)" if name in claimed else ""]
            for name, (i, j) in entries.items()]


def polynomial_rows(polynomials: Mapping[str, Sequence[float]]) -> list[list]:
    """Monic polynomials' coefficients below the leading one, one row per polynomial.

    Parameters
    ----------
    polynomials : mapping
        Where the polynomial comes from -> its coefficients, highest power first (as ``numpy.poly``).

    Returns
    -------
    list of list
        The label and the coefficients after the leading one.
    """
    return [[label, *coefficients[1:]] for label, coefficients in polynomials.items()]


def damping_rows(factors: Sequence[float], cases, Mq: float, phugoid: str) -> list[list]:
    """The phugoid and pitch roots of each pitch-damping case.

    Parameters
    ----------
    factors : sequence of float
        The factors on the published pitch damping [-].
    cases : sequence of analysis.numerics.modes.ModeTable
        The modal analysis of each case, in the order of ``factors``.
    Mq : float
        The published ``M_q/I_yy`` [1/s].
    phugoid : str
        The phugoid's mode name in the modal analysis.

    Returns
    -------
    list of list
        Under :data:`DAMPING_COLUMNS`: case, ``M_q/I_yy`` [1/s], phugoid eigenvalue [1/s] and damping ratio [-],
        real part of the pitch root [1/s].
    """
    return [[f"{f:g} × Mq", f * Mq, mt[phugoid].eigenvalue, mt[phugoid].zeta, mt["pitch"].eigenvalue.real]
            for f, mt in zip(factors, cases)]


def bandwidth_rows(record: Mapping) -> list[list]:
    """ADS-33E-PRF's bandwidth quantities of a pitch response record: name, value (NaN when not defined), unit.

    Parameters
    ----------
    record : mapping
        The ``"bandwidth"`` part of :meth:`analysis.numerics.responses.OnAxisResponse.to_record`: ``omega_bw_phase``,
        ``omega_180``, ``omega_bw_gain``, ``omega_bw`` [rad/s] and ``tau_p`` [s], with ``omega_unit`` and
        ``tau_p_unit``.

    Returns
    -------
    list of list
        Under :data:`BANDWIDTH_COLUMNS`, in that order.
    """
    return [[k, record[k] if record[k] is not None else float("nan"), record[u]] for k, u in
            (("omega_bw_phase", "omega_unit"), ("omega_180", "omega_unit"), ("omega_bw_gain", "omega_unit"),
             ("omega_bw", "omega_unit"), ("tau_p", "tau_p_unit"))]

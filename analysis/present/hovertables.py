"""The hover case study's tables: the parameter polynomials, Newton's iterations, singular values, PBH headers."""

from __future__ import annotations

import numpy as np

from analysis.numerics.controllability import PBHResult
from analysis.numerics.matrixstudy import sort_eigenvalues

__all__ = ["PARAMETER_COLUMNS", "ITERATION_COLUMNS", "SINGULAR_VALUE_COLUMNS", "RATIO_COLUMNS", "EIGENVALUE_COLUMNS",
           "parameter_rows", "iteration_rows", "singular_value_rows", "pbh_columns", "ratio_rows", "eigenvalue_rows",
           "side_by_side_labels", "rate_labels", "SINGULAR_VALUE_SPEC", "diagonal_text"]

#: Headers of :func:`parameter_rows` (the source states no units).
PARAMETER_COLUMNS = ["parameter", "factor", "c2 (θo²) [unstated]", "c1 (θo) [unstated]", "c0 [unstated]",
                     "value at (x0, u0) [unstated]", "garbled, interpreted"]

#: Headers of :func:`iteration_rows`.
ITERATION_COLUMNS = ["iteration [-]", "‖f‖ [unstated]", "‖Δw‖ [unstated]"]

#: Headers of :func:`ratio_rows`.
RATIO_COLUMNS = ["ratio", "θo² [-]", "θo [-]", "1 [-]"]

#: Headers of :func:`eigenvalue_rows`.
EIGENVALUE_COLUMNS = ["eigenvalue, computed A [unstated]", "eigenvalue, printed A of eq. (3.19) [unstated]"]

#: Headers of :func:`singular_value_rows`.
SINGULAR_VALUE_COLUMNS = ["matrix", "scaling", "i [-]", "σ_i [-]", "tol [-]", "σ_i / tol [-]", "counted in rank"]


def parameter_rows(model, x, u) -> list[list]:
    """The parameter polynomials of eq. (3.16), ``p = factor (c2 theta_o^2 + c1 theta_o + c0)``, and ``w_c``.

    Parameters
    ----------
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model.
    x, u : array_like
        The state and input at which the values are given [unstated].

    Returns
    -------
    list of list
        Per parameter: name, factor, ``c2, c1, c0`` and the value at ``(x, u)`` [unstated], and ``"yes"`` when the
        printed polynomial was garbled and is interpreted; last the constant ``w_c``.
    """
    values = model.parameter_values(x, u)
    rows = []
    for name, p in model.parameters.items():
        c2, c1, c0 = p.coefficients
        rows.append([name, p.factor, c2, c1, c0, values[name], "yes" if p.interpretation else ""])
    rows.append(["w_c", "constant", "–", "–", model.w_c, model.w_c, ""])
    return rows


def iteration_rows(result) -> list[list]:
    """Newton's iterations (:data:`ITERATION_COLUMNS`): index, residual norm and step norm [unstated].

    Parameters
    ----------
    result : analysis.numerics.newton.SolveResult
        A solution (its ``history``).

    Returns
    -------
    list of list
        One row per iterate.
    """
    return [[k, h["residual_norm"], h["step_norm"]] for k, h in enumerate(result.history)]


def singular_value_rows(ranks: dict) -> list[list]:
    """Singular values of some matrices under several scalings, with the tolerance and ``sigma_i / tol``.

    Parameters
    ----------
    ranks : dict
        Matrix name -> {scaling -> :class:`~analysis.numerics.controllability.RankResult`}.

    Returns
    -------
    list of list
        Under :data:`SINGULAR_VALUE_COLUMNS`: matrix, scaling, index (1-based), ``sigma_i``, ``tol``, the margin
        ``sigma_i / tol`` [-] and whether it is counted in the rank.
    """
    rows = []
    for what, by_scaling in ranks.items():
        for how, r in by_scaling.items():
            for i, (s, m) in enumerate(zip(r.singular_values, r.margins)):
                rows.append([what, how, i + 1, float(s), r.tol, float(m), i < r.rank])
    return rows


def pbh_columns(eigenvalue_unit: str) -> list[str]:
    """The headers of :meth:`PBHResult.rows <analysis.numerics.controllability.PBHResult.rows>` with the model's
    eigenvalue unit, and ``[-]`` on the multiplicity and the ranks.

    Parameters
    ----------
    eigenvalue_unit : str
        The unit of the eigenvalues, e.g. ``"unstated"``.

    Returns
    -------
    list of str
        The headers.
    """
    _, *rest = PBHResult.COLUMNS                         # the eigenvalue column gets the model's unit
    return [f"λ [{eigenvalue_unit}]"] + [c + " [-]" if c.startswith(("multiplicity", "rank")) else c for c in rest]


def ratio_rows(ratios: dict) -> list[list]:
    """Rows of :data:`RATIO_COLUMNS`: the ratio's name and its three coefficient ratios ``(c2, c1, c0)`` [-].

    Parameters
    ----------
    ratios : dict
        Name -> three ratios, as :func:`analysis.helicopter.hover_studies.moment_force_ratios` gives them [-].

    Returns
    -------
    list of list
        One row per ratio.
    """
    return [[k, *v] for k, v in ratios.items()]


def eigenvalue_rows(A_computed, A_printed) -> list[list]:
    """Rows of :data:`EIGENVALUE_COLUMNS`: the eigenvalues of both matrices, each sorted by real part, side by side.

    Parameters
    ----------
    A_computed, A_printed : array_like
        The linearized A and the printed one of eq. (3.19) [unstated].

    Returns
    -------
    list of list
        ``[computed, printed]`` per index [unstated].
    """
    return [[a, b] for a, b in zip(sort_eigenvalues(np.linalg.eigvals(A_computed)),
                                   sort_eigenvalues(np.linalg.eigvals(A_printed)))]


def side_by_side_labels(names, unit: str) -> list[str]:
    """Column labels of a computed matrix beside its printed one: ``"<name> (computed) [unit]"``, then printed.

    Parameters
    ----------
    names : sequence of str
        The columns' variables.
    unit : str
        Their unit (``"unstated"``).

    Returns
    -------
    list of str
        Twice as many labels as names.
    """
    return [f"{s} (computed) [{unit}]" for s in names] + [f"{s} (printed) [{unit}]" for s in names]


def rate_labels(names, unit: str) -> list[str]:
    """Row labels of a state matrix: ``"<name>' [unit]"``, the prime for the time derivative.

    Parameters
    ----------
    names : sequence of str
        The states.
    unit : str
        Their unit (``"unstated"``).

    Returns
    -------
    list of str
        One label per state.
    """
    return [f"{s}' [{unit}]" for s in names]


#: Formats of the columns of :func:`singular_value_rows`.
SINGULAR_VALUE_SPEC = [".0f", ".0f", ".0f", ".4e", ".2e", ".3e", ".0f"]


def diagonal_text(T) -> str:
    """The diagonal of a scaling matrix as text, ``"1, 0.5, 2"`` (``g`` format).

    Parameters
    ----------
    T : array_like
        A square matrix [-].

    Returns
    -------
    str
        Its diagonal entries, comma-separated.
    """
    return ", ".join(f"{t:g}" for t in np.diag(T))

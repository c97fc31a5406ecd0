"""Trim results as table records: convergence columns, symbols of declared variables, edge-of-envelope rows."""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from analysis.base.units import KNOT
from analysis.helicopter.trim import TABLE_3_1, VARIANTS, declaration, jacobian_null_direction
from analysis.numerics.newton import convergence_order

__all__ = ["SYMBOLS", "CONVERGENCE_COLUMNS", "EDGE_COLUMNS", "symbols", "target_symbols", "convergence",
           "measured_order", "edge_record", "variant_rows", "trim_caption", "largest_components"]

_DEG = 180 / math.pi

#: Display symbols of trim variables (names not listed are shown as they are).
SYMBOLS = {"theta_c": "θc", "theta_1c": "θ1c", "theta_1s": "θ1s", "theta_cr": "θcr", "phi": "φ", "theta": "θ",
           "gamma_v": "γv", "gamma_h": "γh", "a1": "a1", "b1": "b1", "omega_i": "ωi", "turn_rate": "ψ'",
           "Omega": "Ω", "V": "V"}

#: Headers of the :func:`convergence` columns.
CONVERGENCE_COLUMNS = ["iterations [-]", "residual [m/s², rad/s²]"]

#: Headers (the keys) of an :func:`edge_record`.
EDGE_COLUMNS = ["V [kt]", "θ_c [deg]", "θ_cr [deg]", "θ [deg]", "a1 [deg]", "b1 [deg]", "μ [-]", "disc AoA [deg]",
                "C_T/C_T,max [-]", "C_T,tr/C_T,max,tr [-]", "inflow iterations main / tail [-]", "K_ht [-]",
                "P_req [W]", "smallest singular value [mixed]", "cond(J) [-]"]


def symbols(names: Sequence[str]) -> str:
    """Trim variables as symbols, comma separated (``["theta_c", "phi"]`` -> ``"θc, φ"``).

    Parameters
    ----------
    names : sequence of str
        Variable names of a trim declaration.

    Returns
    -------
    str
        The symbols.
    """
    return ", ".join(SYMBOLS.get(n, n) for n in names)


def target_symbols(names: Sequence[str]) -> str:
    """Trim targets with ``_dot`` written as a prime (``"u_dot"`` -> ``"u'"``), comma separated.

    Parameters
    ----------
    names : sequence of str
        Target names of a trim declaration.

    Returns
    -------
    str
        The targets.
    """
    return ", ".join(t[:-4] + "'" if t.endswith("_dot") else t for t in names)


def convergence(result) -> list:
    """The convergence columns of a trim (:data:`CONVERGENCE_COLUMNS`).

    Parameters
    ----------
    result : analysis.helicopter.trim.TrimResult
        A trim.

    Returns
    -------
    list
        ``[iterations [-], final residual norm [m/s², rad/s²]]``.
    """
    return [result.iterations, result.residual_norm]


def measured_order(result) -> np.ndarray:
    """Measured order of convergence of a trim's iterations, residuals below 1e-12 left out.

    Parameters
    ----------
    result : analysis.helicopter.trim.TrimResult
        A trim (its ``residual_norms`` per iteration).

    Returns
    -------
    numpy.ndarray
        Orders ``q_k`` (:func:`analysis.numerics.newton.convergence_order`) [-].
    """
    e = result.residual_norms[result.residual_norms > 1e-12]
    return convergence_order(e)


def edge_record(result, heli, params) -> dict:
    """One trim near the edge of the envelope as a record keyed by :data:`EDGE_COLUMNS`.

    Parameters
    ----------
    result : analysis.helicopter.trim.TrimResult
        A level-flight trim.
    heli : analysis.helicopter.xcell.Helicopter
        The model it was trimmed on (for the Jacobian's singular values).
    params : analysis.helicopter.xcell.Params
        Its parameters (``C_T_max_mr``, ``C_T_max_tr``).

    Returns
    -------
    dict
        Speed [kt], controls and attitudes [deg], advance ratio and disc angle of attack [-, deg], thrust
        coefficients over their limits [-], inflow iterations, K_ht [-], power [W], the smallest singular value of
        the trim Jacobian [mixed] and its condition number [-].
    """
    o, v = result.outputs, result.values
    s = jacobian_null_direction(result, heli)["singular_values"]
    values = [result.problem.condition.V / KNOT, v["theta_c"] * _DEG, v["theta_cr"] * _DEG, v["theta"] * _DEG,
              v["a1"] * _DEG, v["b1"] * _DEG, o["mu"], math.degrees(math.atan2(o["mu_z"], o["mu"])),
              o["C_T_mr"] / params.C_T_max_mr, o["C_T_tr"] / params.C_T_max_tr, "%d / %d" % o["inflow_iterations"],
              o["K_ht"], o["P_req"], s[-1], s[0] / s[-1]]
    return dict(zip(EDGE_COLUMNS, values))


def variant_rows(key: str, heli, published: dict) -> list[list]:
    """The declared variables and targets of a trim variant beside those of the Table 3.1 row it varies.

    Parameters
    ----------
    key : str
        Key of :data:`analysis.helicopter.trim.VARIANTS`.
    heli : analysis.helicopter.xcell.Helicopter
        The model (for the declarations' closure).
    published : dict
        :func:`analysis.helicopter.trim.table_3_1_published`.

    Returns
    -------
    list of list
        Two rows: ``[declaration, trim variables, trim targets, prescribed [SI]]``.
    """
    row_key, factory = VARIANTS[key]
    dv, dr = declaration(factory(), heli), declaration(TABLE_3_1[row_key](), heli)
    return [[published[row_key]["row"] + " (Table 3.1)", symbols(dr["variables"]), target_symbols(dr["targets"]),
             "; ".join(dr["prescribed"])],
            [factory().row + " (variant)", symbols(dv["variables"]), target_symbols(dv["targets"]),
             "; ".join(dv["prescribed"])]]


def trim_caption(model) -> str:
    """The trim of a linear model in words, for a table caption.

    Parameters
    ----------
    model : analysis.helicopter.linmodel.LinearizedModel
        A linear model with its trim (``V``, ``U0``, ``V0``, ``W0`` [m/s], ``theta0``, ``phi0`` [rad]).

    Returns
    -------
    str
        ``"V = ... m/s (... kt): U0 = ... m/s, W0 = ..., V0 = ..., θ0 = ...°, φ0 = ...°"``.
    """
    return (f"V = {model.V:g} m/s ({model.V / KNOT:.1f} kt): U0 = {model.U0:.3f} m/s, W0 = {model.W0:.3f} m/s, "
            f"V0 = {model.V0:.3f} m/s, θ0 = {np.degrees(model.theta0):.3f}°, φ0 = {np.degrees(model.phi0):.3f}°")


def largest_components(components: dict, k: int = 3) -> list[str]:
    """The names of the largest components of a direction, by magnitude.

    Parameters
    ----------
    components : dict
        Name -> component, e.g. the targets of a Jacobian's null direction
        (:func:`analysis.helicopter.trim.jacobian_null_direction`) [-].
    k : int
        How many [-].

    Returns
    -------
    list of str
        The ``k`` names of largest ``|component|``, largest first (ties in the given order).
    """
    return sorted(components, key=_magnitude_of(components))[:k]


def _magnitude_of(components: dict):
    def key(name):
        return -abs(components[name])
    return key

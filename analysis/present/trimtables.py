"""Trim results as table records: convergence columns, symbols of declared variables, edge-of-envelope rows."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.base.units import KNOT
from analysis.base.states import RIGID_BODY_STATES
from analysis.helicopter.trim import (TABLE_3_1, VARIANTS, declaration, jacobian_null_direction, residual_function,
                                      table_3_1_published)

__all__ = ["SYMBOLS", "CONVERGENCE_COLUMNS", "EDGE_COLUMNS", "PROBLEM_COLUMNS", "HOVER_COLUMNS", "METHOD_COLUMNS",
           "TABLE31_COLUMNS", "QUANTITIES", "symbols", "target_symbols", "convergence",
           "edge_record", "edge_rows", "variant_rows", "trim_caption", "largest_components", "problem_rows",
           "hover_rows", "method_rows", "Table31Row", "table31_rows", "trim_columns", "trim_rows", "TURN_COLUMNS",
           "turn_rows", "BANK_COLUMNS", "bank_rows", "AUTOROTATION_COLUMNS", "autorotation_rows",
           "FREE_ROTOR_COLUMNS", "free_rotor_rows", "VARIANT_COLUMNS", "CLIMB_QUANTITIES", "LONGITUDINAL_QUANTITIES",
           "LATERAL_QUANTITIES"]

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


#: Headers of :func:`problem_rows`.
PROBLEM_COLUMNS = ["trim variable", "origin", "step Δh [rad or rad/s]", "initial guess [rad or rad/s]",
                   "trim target [m/s², rad/s²]"]

#: Headers of :func:`hover_rows`.
HOVER_COLUMNS = ["quantity", "value", "unit"]

#: Headers of :func:`method_rows`.
METHOD_COLUMNS = ["method", "iterations [-]", "model evaluations [-]", "measured order [-]", "cond(J) [-]"]

#: Headers of :meth:`Table31Row.row`.
TABLE31_COLUMNS = ["flight condition", "trim variables (declared)", "trim targets (declared)",
                   "model closure: variables / targets", "published variables (as printed)", "difference"]

#: Headers of :func:`turn_rows`.
TURN_COLUMNS = ["ψ' [rad/s]", "φ [deg]", "φ − φ_level [deg]", "atan(Vψ'/g) [deg]", "n [-]", "1/cos [-]",
                "p [rad/s]", "q [rad/s]", "r [rad/s]", "β [deg]", *CONVERGENCE_COLUMNS]

#: Headers of :func:`bank_rows`.
BANK_COLUMNS = ["φ − φ_level [deg]", "φ [deg]", "ψ' [rad/s]", "g tan(φ − φ_level)/V [rad/s]", "atan(Vψ'/g) [deg]",
                "n [-]", "1/cos [-]", "θc [deg]", *CONVERGENCE_COLUMNS]

#: Headers of :func:`autorotation_rows`.
AUTOROTATION_COLUMNS = ["V [m/s]", "V cos γv [m/s]", "γv [deg]", "descent rate [m/s]", "P_level/W [m/s]",
                        "θc [deg]", "Ω [rad/s]", "net torque [N m]", "V_d / v_h [-]", "wake state",
                        *CONVERGENCE_COLUMNS]

#: Headers of :func:`free_rotor_rows`.
FREE_ROTOR_COLUMNS = ["θc [deg]", "Ω [rad/s]", "Ω [rpm]", "V [m/s]", "V_c [m/s]", "T [N]", "net torque [N m]",
                      "V_d / v_h [-]", "wake state", *CONVERGENCE_COLUMNS]

_RPM = 60 / (2 * math.pi)  # [rpm per rad/s]
_V_INDEX = RIGID_BODY_STATES.index("v")
_PQR = [RIGID_BODY_STATES.index(n) for n in ("p", "q", "r")]

#: Quantities of a trim by name, for :func:`trim_rows`: the column header and the value of a
#: :class:`~analysis.helicopter.trim.TrimResult` in the header's unit (angles in degrees).
QUANTITIES = {
    "V": ("V [m/s]", lambda r: r.problem.condition.V),
    "theta_c": ("θc [deg]", lambda r: r.value("theta_c") * _DEG),
    "theta_1s": ("θ1s [deg]", lambda r: r.value("theta_1s") * _DEG),
    "theta_1c": ("θ1c [deg]", lambda r: r.value("theta_1c") * _DEG),
    "theta_cr": ("θcr [deg]", lambda r: r.value("theta_cr") * _DEG),
    "phi": ("φ [deg]", lambda r: r.value("phi") * _DEG),
    "theta": ("θ [deg]", lambda r: r.value("theta") * _DEG),
    "gamma_v": ("γv [deg]", lambda r: r.gamma_v * _DEG),
    "gamma_h": ("γh [deg]", lambda r: r.gamma_h * _DEG),
    "beta": ("β [deg]", lambda r: math.asin(r.X[_V_INDEX] / r.problem.condition.V) * _DEG),
    "climb_rate": ("V_c [m/s]", lambda r: r.climb_rate),
    "P_req": ("P [W]", lambda r: r.outputs["P_req"]),
    "T_mr": ("T [N]", lambda r: r.outputs["T_mr"]),
}


#: The :data:`QUANTITIES` of the climb and descent table.
CLIMB_QUANTITIES = ("theta_c", "gamma_v", "climb_rate", "P_req", "T_mr", "theta")
#: Those of the longitudinal static stability table (collective held, speed varied).
LONGITUDINAL_QUANTITIES = ("V", "theta_1s", "gamma_v", "theta", "theta_cr")
#: Those of the lateral static stability table (collective held, sideslip prescribed).
LATERAL_QUANTITIES = ("gamma_h", "beta", "theta_1c", "theta_cr", "phi", "gamma_v")


def trim_columns(names: Sequence[str]) -> list[str]:
    """The headers of :func:`trim_rows`: those of the named :data:`QUANTITIES`, then :data:`CONVERGENCE_COLUMNS`.

    Parameters
    ----------
    names : sequence of str
        Keys of :data:`QUANTITIES`.

    Returns
    -------
    list of str
        The headers, with their units.
    """
    return [QUANTITIES[n][0] for n in names] + CONVERGENCE_COLUMNS


def trim_rows(trims: Sequence, names: Sequence[str]) -> list[list]:
    """One row per trim: the named :data:`QUANTITIES` [their header's unit] and the :func:`convergence` columns.

    Parameters
    ----------
    trims : sequence of analysis.helicopter.trim.TrimResult
        The trims, one row each.
    names : sequence of str
        Keys of :data:`QUANTITIES`, in column order.

    Returns
    -------
    list of list
        The rows, with the headers of :func:`trim_columns`.
    """
    return [[QUANTITIES[n][1](r) for n in names] + convergence(r) for r in trims]


def turn_rows(turns: Sequence, forces: Sequence, phi0: float, g: float) -> list[list]:
    """Coordinated turns with the turn rate prescribed, beside the level-turn relations (:data:`TURN_COLUMNS`).

    Level turn: ``tan(phi) = V psi' / g``, ``n = 1 / cos(phi)``.

    Parameters
    ----------
    turns : sequence of analysis.helicopter.trim.TrimResult
        The turn trims.
    forces : sequence of analysis.helicopter.trim.TurnForce
        Their resultant forces (:func:`analysis.helicopter.trim.turn_force`).
    phi0 : float
        Roll angle of the wings-level trim [rad].
    g : float
        Gravity [m/s²].

    Returns
    -------
    list of list
        Turn rate [rad/s], roll and its change from wings level [deg], ``atan(V psi'/g)`` [deg], load factor and
        ``1/cos`` [-], body rates p, q, r [rad/s], sideslip ``asin(v/V)`` [deg], convergence.
    """
    rows = []
    for r, f in zip(turns, forces):
        w, V = r.problem.condition.turn_rate, r.problem.condition.V
        rows.append([w, r.values["phi"] * _DEG, (r.values["phi"] - phi0) * _DEG, math.atan(V * w / g) * _DEG,
                     f.load_factor, 1 / math.cos(math.atan(V * w / g)), *(r.X[i] for i in _PQR),
                     math.asin(r.X[_V_INDEX] / V) * _DEG, *convergence(r)])
    return rows


def bank_rows(banks: Sequence, rates, expect, load_factors, phi0: float, g: float) -> list[list]:
    """Coordinated turns with the bank prescribed, beside the level-turn relations (:data:`BANK_COLUMNS`).

    Parameters
    ----------
    banks : sequence of analysis.helicopter.trim.TrimResult
        The bank-angle trims.
    rates : sequence of float
        Their turn rates [rad/s].
    expect : sequence of float
        ``atan(V psi' / g)`` of each [rad].
    load_factors : sequence of float
        Their load factors [-].
    phi0 : float
        Roll angle of the wings-level trim [rad].
    g : float
        Gravity [m/s²].

    Returns
    -------
    list of list
        Bank from wings level and roll [deg], turn rate and ``g tan(phi - phi_level)/V`` [rad/s],
        ``atan(V psi'/g)`` [deg], load factor and ``1/cos`` [-], collective [deg], convergence.
    """
    return [[(r.value("phi") - phi0) * _DEG, r.value("phi") * _DEG, rr,
             g * math.tan(r.value("phi") - phi0) / r.problem.condition.V, e * _DEG, n, 1 / math.cos(e),
             r.values["theta_c"] * _DEG, *convergence(r)]
            for r, rr, e, n in zip(banks, rates, expect, load_factors)]


def autorotation_rows(states: Sequence, energy: Sequence) -> list[list]:
    """Autorotation trims with the energy estimate of their descent rate (:data:`AUTOROTATION_COLUMNS`).

    Parameters
    ----------
    states : sequence of analysis.helicopter.trim.Autorotation
        The trims (:func:`analysis.helicopter.trim.autorotation_state`).
    energy : sequence of float
        Power of level flight at each one's horizontal speed over the weight [m/s].

    Returns
    -------
    list of list
        Speeds [m/s], flight-path angle [deg], descent rate and estimate [m/s], collective [deg], rotor speed
        [rad/s], net torque [N m], ``V_d / v_h`` [-], wake state, convergence.
    """
    return [[a.V, a.V_horizontal, a.gamma_v * _DEG, a.descent_rate, e, a.theta_c * _DEG, a.Omega, a.net_torque,
             a.wake["descent_ratio"], a.wake["state"], *convergence(a.trim)] for a, e in zip(states, energy)]


def free_rotor_rows(states: Sequence) -> list[list]:
    """Free-rotor autorotation trims (:data:`FREE_ROTOR_COLUMNS`).

    Parameters
    ----------
    states : sequence of analysis.helicopter.trim.Autorotation
        The trims.

    Returns
    -------
    list of list
        Collective [deg], rotor speed [rad/s, rpm], airspeed and climb rate [m/s], thrust [N], net torque [N m],
        ``V_d / v_h`` [-], wake state, convergence.
    """
    return [[a.theta_c * _DEG, a.Omega, a.Omega * _RPM, a.V, a.climb_rate, a.thrust, a.net_torque,
             a.wake["descent_ratio"], a.wake["state"], *convergence(a.trim)] for a in states]


def problem_rows(problem, heli) -> list[list]:
    """The declared trim problem with the model's closure, one row per trim variable (:data:`PROBLEM_COLUMNS`).

    Parameters
    ----------
    problem : analysis.helicopter.trim.TrimProblem
        A declared problem (a row of Table 3.1).
    heli : analysis.helicopter.xcell.Helicopter
        The model (its closure: the rotor states that must also be steady).

    Returns
    -------
    list of list
        ``[variable, origin ("Table 3.1" or "model closure"), step [rad or rad/s], initial guess [rad or rad/s],
        target [m/s², rad/s²]]`` per variable.
    """
    _, names, steps, guesses, targets = residual_function(problem, heli)
    return [[n, "Table 3.1" if i < len(problem.variables) else "model closure", h, g0, t]
            for i, (n, h, g0, t) in enumerate(zip(names, steps, guesses, targets))]


def hover_rows(result) -> list[list]:
    """A hover trim's controls, attitudes and rotor quantities (:data:`HOVER_COLUMNS`).

    Parameters
    ----------
    result : analysis.helicopter.trim.TrimResult
        The hover trim.

    Returns
    -------
    list of list
        ``[quantity, value, unit]``: the trim variables and tilts [deg], throttle [-], thrusts [N], ``C_T`` and
        ``lambda_0`` [-], induced velocity [m/s], powers [W].
    """
    o = result.outputs
    rows = [[k, result.values[k] * _DEG, "deg"] for k in ("theta_c", "theta_1s", "theta_1c", "theta_cr", "phi",
                                                          "theta", "a1", "b1")]
    return rows + [["throttle", o["throttle"], "-"], ["main rotor thrust T", o["T_mr"], "N"],
                   ["thrust coefficient C_T", o["C_T_mr"], "-"], ["induced inflow λ0", o["lambda0_mr"], "-"],
                   ["induced velocity v_i", o["v_i_mr"], "m/s"], ["main rotor power", o["P_mr"], "W"],
                   ["tail rotor thrust", o["T_tr"], "N"], ["tail rotor power", o["P_tr"], "W"],
                   ["total shaft power", o["P_req"], "W"]]


def method_rows(newton, chord, broyden, scipy) -> list[list]:
    """The convergence of one trim by four solvers (:data:`METHOD_COLUMNS`).

    Parameters
    ----------
    newton, chord, broyden : analysis.helicopter.trim.TrimResult
        The trim by Newton's, the chord and Broyden's method.
    scipy : analysis.helicopter.trim.TrimResult
        The same by :func:`analysis.helicopter.trim.trim_scipy`.

    Returns
    -------
    list of list
        ``[method, iterations [-], model evaluations [-], measured order [-], cond(J) [-]]``: the order is
        Newton's last measured order (``TrimResult.measured_order``) and the chord method's median; NaN where it
        is not measured.
    """
    nan = float("nan")
    return [["Newton", newton.iterations, newton.n_evals, newton.measured_order[-1], newton.cond],
            ["chord", chord.iterations, chord.n_evals, float(np.median(chord.measured_order)), chord.cond],
            ["Broyden", broyden.iterations, broyden.n_evals, nan, broyden.cond],
            ["scipy root (hybr)", "–", scipy.n_evals, nan, nan]]


@dataclass(frozen=True)
class Table31Row:
    """A row of Table 3.1 as declared, beside the published reading.

    Attributes
    ----------
    key : str
        Key of :data:`analysis.helicopter.trim.TABLE_3_1`.
    condition : str
        The flight condition as published.
    variables, targets : list of str
        The declared trim variables and targets.
    closure_variables, closure_targets : list of str
        The model's closure (rotor states and their targets).
    printed : str
        The published variables as the PDF extraction prints them.
    differ_variables, differ_targets : list of str
        Names declared but not published, then published but not declared.
    explanation : str
        Why they differ (``""`` when they do not, ``"unexplained"`` when no explanation is given).
    """

    key: str
    condition: str
    variables: list
    targets: list
    closure_variables: list
    closure_targets: list
    printed: str
    differ_variables: list
    differ_targets: list
    explanation: str

    @property
    def differ(self) -> list:
        """The differing variables, then the differing targets."""
        return self.differ_variables + self.differ_targets

    def row(self) -> list:
        """The record as a table row with :data:`TABLE31_COLUMNS` (the differing variables as symbols)."""
        return [self.condition, symbols(self.variables), target_symbols(self.targets),
                symbols(self.closure_variables) + " / " + target_symbols(self.closure_targets), self.printed,
                "none" if not self.differ else f"{symbols(self.differ_variables)}: " + self.explanation]

    def to_record(self) -> dict:
        """The fields by name, and ``differ``."""
        return {**self.__dict__, "differ": self.differ}


def table31_rows(heli, explain: dict) -> list[Table31Row]:
    """Every row of Table 3.1 declared (:data:`analysis.helicopter.trim.TABLE_3_1`) against its published reading.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The model (for the closure).
    explain : dict
        Key -> why that row's declaration differs from the published one.

    Returns
    -------
    list of Table31Row
        In the order of Table 3.1.
    """
    published = table_3_1_published()
    out = []
    for key, factory in TABLE_3_1.items():
        d, pub = declaration(factory(), heli), published[key]
        dv = ([n for n in d["variables"] if n not in pub["variables"]]
              + [n for n in pub["variables"] if n not in d["variables"]])
        dt = [n for n in d["targets"] if n not in pub["targets"]] + [n for n in pub["targets"] if n not in d["targets"]]
        out.append(Table31Row(key, pub["row"], d["variables"], d["targets"], d["closure_variables"],
                              d["closure_targets"], pub["printed"], dv, dt, explain.get(key, "unexplained")))
    return out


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


def edge_rows(records: Sequence[dict], columns: Sequence[str] = EDGE_COLUMNS) -> list[list]:
    """Rows of :func:`edge_record` records, their cells picked by name.

    Parameters
    ----------
    records : sequence of dict
        :func:`edge_record` records.
    columns : sequence of str
        The keys to show, in order (default all of :data:`EDGE_COLUMNS`).

    Returns
    -------
    list of list
        One row per record, in the units of its keys.
    """
    return [[rec[c] for c in columns] for rec in records]


#: Headers of :func:`variant_rows`.
VARIANT_COLUMNS = ["declaration", "trim variables", "trim targets", "prescribed [SI]"]


def variant_rows(key: str, heli, published: dict) -> list[list]:
    """The declared variables and targets of a trim variant beside those of the Table 3.1 row it varies (headers
    :data:`VARIANT_COLUMNS`).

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

"""The derivatives chapter's tables: the claims, the values and verdicts, the build-up and the flapping study."""

from __future__ import annotations

from typing import Mapping, Sequence

from analysis.helicopter.derivatives import expected_sign, normalised_unit

__all__ = ["CLAIM_COLUMNS", "MODELS", "MISSING", "CONTRIBUTION_ROWS", "ROTATION_KEYS", "FLAP_COLUMNS",
           "RATE_COLUMNS", "ROTATION_COLUMNS", "claim_rows", "value_columns", "value_rows", "dimensional_columns", "dimensional_rows", "buildup_columns",
           "buildup_rows", "contribution_rows", "flap_rows", "rate_rows", "rotation_rows"]

#: Headers of :func:`claim_rows`.
CLAIM_COLUMNS = ["derivative", "name", "sign at hover", "sign in forward flight", "reverses with rotation",
                 "forward sign stated for", "source"]

#: The models of :func:`value_rows`, in column order: the X-Cell at hover and in forward flight, R50, AF25B.
MODELS = ("hover", "forward", "r50", "af25b")

#: The verdict shown where a published model lacks a derivative.
MISSING = {"r50": "not in model", "af25b": "no B matrix"}

#: The rows of :func:`contribution_rows` in the chapter: the components, the fin below the c.g., the c.g. moved.
CONTRIBUTION_ROWS = ["main rotor", "fuselage", "horizontal tail", "vertical fin", "tail rotor", "fin below c.g.",
                     "c.g. forward", "c.g. aft"]

#: The derivatives of :func:`rotation_rows` in the chapter: direct, cross-coupling and control derivatives.
ROTATION_KEYS = ["Xu", "Zw", "Mu", "Mq", "Lv", "Lp", "Nv", "Nr", "Mp", "Lq", "Z_theta_c", "M_theta_1s", "L_theta_1c",
                 "N_theta_cr"]

#: Headers of :func:`flap_rows`.
FLAP_COLUMNS = ["rotor", "response", "eq.", "model [s]", "formula [s]"]

#: Headers of :func:`rate_rows`.
RATE_COLUMNS = ["rotor", "derivative", "from flapping [N m s/rad]", "main rotor alone [N m s/rad]",
                "complete [N m s/rad]", "expected sign"]

#: Headers of :func:`rotation_rows`.
ROTATION_COLUMNS = ["derivative", "clockwise (X-Cell) [SI]", "counter-clockwise [SI]", "sign reversed", "unit (SI)"]


def claim_rows(claims) -> list[list]:
    """The derivatives of Sect. 3.4 under :data:`CLAIM_COLUMNS`: key, name, signs as argued, rotation, source.

    Parameters
    ----------
    claims : sequence of analysis.helicopter.derivatives.Claim
        The claims, in the text's order.

    Returns
    -------
    list of list
        One row per claim; an unstated sign reads ``not stated``, an unstated configuration ``the helicopter``.
    """
    return [[c.key, c.name, c.hover or "not stated", c.forward or "not stated", "yes" if c.rotation_dependent else "no",
             c.applies_to or "the helicopter", c.source] for c in claims]


def value_columns(V_F: float) -> list[str]:
    """Headers of :func:`value_rows`: a value and a verdict per model of :data:`MODELS`, then the unit.

    Parameters
    ----------
    V_F : float
        The X-Cell's forward-flight speed [m/s].

    Returns
    -------
    list of str
    """
    return ["derivative", "name", "X-Cell hover", "verdict", f"X-Cell {V_F:g} m/s", "verdict", "R50 hover", "verdict",
            "AF25B 40 kt", "verdict", "unit (feet)"]


def value_rows(claims, values: Mapping[str, Mapping[str, float]], verdicts: Mapping[tuple, str]) -> list[list]:
    """Normalised derivatives in feet-based units with their sign verdicts, one row per claim.

    Parameters
    ----------
    claims : sequence of analysis.helicopter.derivatives.Claim
        The claims, in the text's order.
    values : mapping
        Model of :data:`MODELS` -> derivative key -> normalised value [feet-based unit, e.g. 1/s, rad/(ft s)]; a
        published model may lack a key.
    verdicts : mapping
        ``(key, model)`` -> the verdict shown beside the value.

    Returns
    -------
    list of list
        Under :func:`value_columns`: key, name, value and verdict per model (NaN and :data:`MISSING` where a
        published model lacks the derivative), and the unit in feet.
    """
    rows = []
    for cl in claims:
        k = cl.key
        row = [k, cl.name]
        for model in MODELS:
            if k in values[model]:
                row += [values[model][k], verdicts[(k, model)]]
            else:
                row += [float("nan"), MISSING[model]]
        row.append(normalised_unit(k, "ft"))
        rows.append(row)
    return rows


def dimensional_columns(V_F: float) -> list[str]:
    """Headers of :func:`dimensional_rows`.

    Parameters
    ----------
    V_F : float
        The X-Cell's forward-flight speed [m/s].

    Returns
    -------
    list of str
    """
    return ["derivative", "name", "X-Cell hover", f"X-Cell {V_F:g} m/s", "unit (SI)"]


def dimensional_rows(keys: Sequence[str], by_key: Mapping, der: Mapping) -> list[list]:
    """Dimensional X-Cell derivatives at hover and in forward flight, with their SI unit.

    Parameters
    ----------
    keys : sequence of str
        The derivatives, in order.
    by_key : mapping
        Key -> :class:`~analysis.helicopter.derivatives.Claim` (for the name).
    der : mapping
        ``"hover"`` and ``"forward"`` -> :class:`analysis.helicopter.dimensional.Derivatives` [SI].

    Returns
    -------
    list of list
        Key, name, hover value, forward value [SI] and unit.
    """
    return [[k, by_key[k].name, der["hover"][k], der["forward"][k], der["hover"].unit(k)] for k in keys]


def buildup_columns(first: str, keys: Sequence[str], units: Mapping[str, str]) -> list[str]:
    """Headers of :func:`buildup_rows` and :func:`contribution_rows`: ``first``, then each derivative with its unit.

    Parameters
    ----------
    first : str
        Header of the first column.
    keys : sequence of str
        The derivatives.
    units : mapping
        Derivative -> its SI unit.

    Returns
    -------
    list of str
    """
    return [first] + [f"{k} [{units[k]}]" for k in keys]


def buildup_rows(table: Mapping, configs: Sequence[str], keys: Sequence[str]) -> list[list]:
    """Dimensional derivatives per configuration of a build-up.

    Parameters
    ----------
    table : mapping
        Configuration -> key -> derivative [SI], from :func:`analysis.helicopter.derivatives.buildup`.
    configs : sequence of str
        The configurations, in row order.
    keys : sequence of str
        The derivatives, in column order.

    Returns
    -------
    list of list
        Configuration name and its derivatives [SI].
    """
    return [[name, *[table[name][k] for k in keys]] for name in configs]


def contribution_rows(contrib: Mapping, names: Sequence[str], keys: Sequence[str], V_F: float) -> list[list]:
    """Each component's contribution at hover and in forward flight, the two conditions of a component together.

    Parameters
    ----------
    contrib : mapping
        ``"hover"`` and ``"forward"`` -> component -> key -> contribution [SI].
    names : sequence of str
        The components, in row order.
    keys : sequence of str
        The derivatives, in column order.
    V_F : float
        The forward-flight speed, in the row label [m/s].

    Returns
    -------
    list of list
        ``"<component> (<condition>)"`` and its contributions [SI].
    """
    return [[f"{name} ({'hover' if c == 'hover' else f'{V_F:g} m/s'})", *[contrib[c][name][k] for k in keys]]
            for name in names for c in contrib]


def flap_rows(flap: Mapping, equations: Mapping[tuple, str], rotor_names: Mapping[float, str]) -> list[list]:
    """Quasi-static tip-path-plane tilt per body rate, model against eqs. (3.21)-(3.24), per rotation direction.

    Parameters
    ----------
    flap : mapping
        Rotation (+1 or -1) -> :class:`~analysis.helicopter.flapstudy.FlapStudy`.
    equations : mapping
        ``(flap, rate)`` -> the equation's number, in row order.
    rotor_names : mapping
        Rotation -> its name.

    Returns
    -------
    list of list
        Under :data:`FLAP_COLUMNS`: rotor, response, equation, model and formula gain [s].
    """
    return [[rotor_names[r], f"{key[0]} per {key[1]}", eq, fs.gains[key], fs.formula[key]]
            for r, fs in flap.items() for key, eq in equations.items()]


def rate_rows(flap: Mapping, keys: Sequence[str], by_key: Mapping, rotor_names: Mapping[float, str]) -> list[list]:
    """Rate derivatives at hover from the flapping response and from the linear model, per rotation direction.

    Parameters
    ----------
    flap : mapping
        Rotation (+1 or -1) -> :class:`~analysis.helicopter.flapstudy.FlapStudy`.
    keys : sequence of str
        The rate derivatives, e.g. Mq, Lp, Mp, Lq.
    by_key : mapping
        Key -> :class:`~analysis.helicopter.derivatives.Claim` (for the expected sign).
    rotor_names : mapping
        Rotation -> its name.

    Returns
    -------
    list of list
        Under :data:`RATE_COLUMNS`: rotor, derivative, predicted, main rotor alone's and complete value
        [N m s/rad], and the sign the text argues at hover for that rotation.
    """
    return [[rotor_names[r], k, fs.pred[k], fs.rb["main rotor alone"][k], fs.rb["complete"][k],
             expected_sign(by_key[k], "hover", r)] for r, fs in flap.items() for k in keys]


def rotation_rows(keys: Sequence[str], cw: Mapping, ccw: Mapping, units) -> list[list]:
    """Derivatives for both rotation directions and whether their sign reverses.

    Parameters
    ----------
    keys : sequence of str
        The derivatives.
    cw, ccw : mapping
        Key -> derivative of the clockwise and the counter-clockwise rotor [SI].
    units : analysis.helicopter.dimensional.Derivatives
        Gives each key's SI unit (``units.unit(key)``).

    Returns
    -------
    list of list
        Under :data:`ROTATION_COLUMNS`: key, both values [SI], ``cw * ccw < 0`` and the unit.
    """
    return [[k, cw[k], ccw[k], cw[k] * ccw[k] < 0, units.unit(k)] for k in keys]

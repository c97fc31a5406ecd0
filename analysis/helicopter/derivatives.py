"""Stability derivatives of Sect. 3.4: estimates from simple physics (eq. 3.20, flapping response to body rates,
eqs. 3.21-3.24), the text's names and expected signs as data, sign verdicts, and the component build-up of a
derivative on the nonlinear model (every derivative of the nonlinear model comes from :mod:`analysis.helicopter.linmodel`).

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook, Sect. 3.4 (description of
   the stability and control derivatives: the drag damping estimate, eq. (3.20), and the flapping response to
   body rates, eqs. (3.21)-(3.24)).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from analysis.base.units import FT
from analysis.helicopter.linmodel import linearize_trim
from analysis.io import CONFIGURATION, DataError, load_toml

__all__ = ["fuselage_drag", "drag_damping_estimate", "mass_for_drag_damping", "share",
           "Claim", "SignRule", "GRADES", "load_claims", "near_zero_fraction", "STATE_OF_ROW", "expected_sign", "sign_rule",
           "sign_holds", "sign_word",
           "normalised_derivative", "normalised_unit", "published_derivative", "model_normalised",
           "BUILDUP", "COMPONENT_OFF", "buildup", "contributions",
           "flapping_gains", "rate_flapping_formulas", "lag_time", "hub_moment_per_tilt", "rate_derivatives_from_flapping"]


def fuselage_drag(rho, U0, S_ref):
    """Fuselage parasite drag force along body x, ``X_FU = -rho U0^2 S_ref / 2`` (Sect. 3.4, text before eq. 3.20).

    Parameters
    ----------
    rho : float or array_like
        Air density [slug/ft^3] (or [kg/m^3]).
    U0 : float or array_like
        Trim forward speed along body x [ft/s] (or [m/s]).
    S_ref : float or array_like
        Equivalent flat-plate drag area [ft^2] (or [m^2]).

    Returns
    -------
    float or ndarray
        Force [lbf] (or [N]); negative (opposing a positive U0).
    """
    out = -0.5 * np.asarray(rho, float) * np.asarray(U0, float) ** 2 * np.asarray(S_ref, float)
    return float(out) if np.ndim(out) == 0 else out


def drag_damping_estimate(rho, U0, S_ref, m):
    """Fuselage estimate of the normalised drag damping, ``X_u/m = -rho U0 S_ref / m``, eq. (3.20).

    The derivative of :func:`fuselage_drag` with respect to u, divided by the mass. It leaves out the main-rotor
    H-force, so the full ``X_u/m`` of a helicopter is expected to be somewhat more negative.

    Parameters
    ----------
    rho : float or array_like
        Air density [slug/ft^3] (or [kg/m^3]).
    U0 : float or array_like
        Trim forward speed along body x [ft/s] (or [m/s]).
    S_ref : float or array_like
        Equivalent flat-plate drag area [ft^2] (or [m^2]).
    m : float or array_like
        Mass [slug] (or [kg]); it must be in the mass unit of the same system as rho and S_ref.

    Returns
    -------
    float or ndarray
        ``X_u/m`` [1/s] (the same in both unit systems).

    Raises
    ------
    ValueError
        When a mass is not positive.
    """
    m = np.asarray(m, float)
    if np.any(m <= 0):
        raise ValueError(f"mass must be positive, got {m!r}")
    out = -np.asarray(rho, float) * np.asarray(U0, float) * np.asarray(S_ref, float) / m
    return float(out) if np.ndim(out) == 0 else out


def mass_for_drag_damping(Xu_over_m, rho, U0, S_ref):
    """The mass that would make eq. (3.20) give ``Xu_over_m`` [1/s]: ``m = -rho U0 S_ref / (X_u/m)`` [slug or kg].

    Used to say what a published estimate implies when it does not follow from the stated mass.

    Parameters
    ----------
    Xu_over_m : float or array_like
        The normalised drag damping [1/s], negative.
    rho : float or array_like
        Air density [slug/ft^3] (or [kg/m^3]).
    U0 : float or array_like
        Trim forward speed along body x [ft/s] (or [m/s]).
    S_ref : float or array_like
        Equivalent flat-plate drag area [ft^2] (or [m^2]).

    Returns
    -------
    float or ndarray
        The mass [slug] (or [kg]): a float for scalar arguments.
    """
    out = -np.asarray(rho, float) * np.asarray(U0, float) * np.asarray(S_ref, float) / np.asarray(Xu_over_m, float)
    return float(out) if np.ndim(out) == 0 else out


def share(part, total):
    """Fraction of ``total`` explained by ``part`` [-] (e.g. the fuselage share of X_u).

    Parameters
    ----------
    part, total : float or array_like
        Two values in one unit [any].

    Returns
    -------
    float or ndarray
        ``part / total`` [-]: a float for scalar arguments.
    """
    out = np.asarray(part, float) / np.asarray(total, float)
    return float(out) if np.ndim(out) == 0 else out


# --------------------------------------------------------------------------------------------- the text's claims
#: Force/moment symbol -> the state whose derivative row it normalises into (u' for X, ..., r' for N).
STATE_OF_ROW = {"X": "u", "Y": "v", "Z": "w", "L": "p", "M": "q", "N": "r"}
_VELOCITY_STATES = ("u", "v", "w")


@dataclass(frozen=True)
class Claim:
    """One derivative of Sect. 3.4 with the text's name and expected signs (``analysis/data/derivatives_sect3_4``).

    Attributes
    ----------
    key : str
        ``Xu`` style for a stability derivative, ``Z_theta_c`` style for a control power (as
        :class:`analysis.helicopter.dimensional.Derivatives` names them).
    name : str
        The text's name (``drag damping``).
    row, column : str
        Force or moment symbol and the state or input.
    hover, forward : str
        Expected sign ``<0``, ``>0``, ``~0`` or ``""`` (not stated).
    rotation_dependent : bool
        The sign is argued for a counter-clockwise rotor and reverses for a clockwise one.
    applies_to : str
        What the forward-flight sign is stated for, when not the whole helicopter.
    near_zero_reference : str
        For ``~0``: the derivative whose magnitude sets the scale.
    argument, source : str
        The text's argument for the sign, and where it is made.
    hover_grade, forward_grade : str
        How firmly the source states the sign (:data:`GRADES`): ``law`` or ``typical`` (``""`` with no sign).
    hover_basis, forward_basis : str
        The sentence of the source (or the physical argument) the grade rests on.
    query : str
        For a typical sign: what the reviewer asks the supplier when it does not hold (what would explain it).
    configured : tuple of SignRule
        Rules the source ties to a configuration the model file may declare (``[configuration]``): each applies
        in its flight regime when every declaration it names has its value, and replaces the default rule.
    """

    key: str
    name: str
    row: str
    column: str
    hover: str
    forward: str
    rotation_dependent: bool
    applies_to: str
    near_zero_reference: str
    argument: str
    source: str
    hover_grade: str = ""
    forward_grade: str = ""
    hover_basis: str = ""
    forward_basis: str = ""
    query: str = ""
    configured: tuple = ()

    @property
    def is_control(self) -> bool:
        return "_" in self.key


#: How firmly the source states a sign. A ``law`` holds by definition or by a physical argument for every
#: helicopter (a damping opposes its rate; "by definition, the sign of Xu is negative"): breaking it is a fail. A
#: ``typical`` sign holds for a usual configuration and the source says it depends on one ("depending on the
#: location of the stabilizer", "depend on their relative location above or below C.G."): breaking it is a query.
GRADES = ("law", "typical")


@dataclass(frozen=True)
class SignRule:
    """The sign a derivative is held to, in one flight regime and configuration, and how firmly.

    Attributes
    ----------
    sign : str
        ``<0``, ``>0``, ``~0`` or ``""`` (no sign stated).
    grade : str
        ``law`` or ``typical`` (:data:`GRADES`); ``""`` with no sign.
    basis : str
        The sentence of the source (or the physical argument) the sign and its grade rest on.
    query : str
        For a typical sign: the question to the supplier when it does not hold.
    flight : str
        ``hover`` or ``forward``: the regime the rule is for.
    when : dict
        The configuration declarations it requires (empty for the default rule).
    """

    sign: str
    grade: str
    basis: str
    query: str = ""
    flight: str = ""
    when: dict | None = None

    @property
    def declared(self) -> str:
        """The declarations the rule rests on, in words (``""`` for the default rule)."""
        return ", ".join(f"{k} = {str(v).lower() if isinstance(v, bool) else v}" for k, v in (self.when or {}).items())


def load_claims(name: str = "derivatives_sect3_4") -> list[Claim]:
    """The derivatives of Sect. 3.4 in the text's order, from the data file (recorded as a build dependency).

    Parameters
    ----------
    name : str
        Data-file name or path.

    Returns
    -------
    list of Claim
        One per ``[derivative.<key>]`` table, in the file's order.

    Raises
    ------
    DataError
        When a field is missing, a sign is not ``<0``, ``>0``, ``~0`` or empty, or a ``~0`` sign lacks its
        reference.
    """
    data = load_toml(name)
    file = data["__file__"]
    out = []
    for key, d in data.get("derivative", {}).items():
        for f in ("name", "row", "column", "hover", "forward", "argument", "source"):
            if f not in d:
                raise DataError(f"{file}: field 'derivative.{key}.{f}' is missing")
        for f in ("hover", "forward"):
            if d[f] not in ("<0", ">0", "~0", ""):
                raise DataError(f"{file}: field 'derivative.{key}.{f}' must be '<0', '>0', '~0' or '', got {d[f]!r}")
            g = d.get(f"{f}_grade", "")
            if d[f] and g not in GRADES:
                raise DataError(f"{file}: field 'derivative.{key}.{f}_grade' must be one of {list(GRADES)} for the "
                                f"sign {d[f]!r}, got {g!r}")
            if d[f] and not str(d.get(f"{f}_basis", "")).strip():
                raise DataError(f"{file}: field 'derivative.{key}.{f}_basis' is missing: a grade needs the sentence "
                                "it rests on")
            if g == "typical" and not str(d.get("query", "")).strip():
                raise DataError(f"{file}: field 'derivative.{key}.query' is missing: a typical sign needs the "
                                "question to the supplier")
        if "~0" in (d["hover"], d["forward"]) and not d.get("near_zero_reference"):
            raise DataError(f"{file}: field 'derivative.{key}.near_zero_reference' is required for a '~0' sign")
        configured = []
        for k, w in enumerate(d.get("when", [])):
            where = f"derivative.{key}.when[{k}]"
            for f in ("flight", "configuration", "sign", "grade", "basis"):
                if f not in w:
                    raise DataError(f"{file}: field '{where}.{f}' is missing")
            if w["flight"] not in ("hover", "forward") or w["sign"] not in ("<0", ">0", "~0") \
                    or w["grade"] not in GRADES:
                raise DataError(f"{file}: field '{where}' needs flight hover|forward, sign <0|>0|~0 and grade "
                                f"law|typical, got {w['flight']!r}, {w['sign']!r}, {w['grade']!r}")
            if w["grade"] == "typical" and not str(w.get("query", d.get("query", ""))).strip():
                raise DataError(f"{file}: field '{where}.query' is missing: a typical sign needs its question")
            cfg = w["configuration"]
            bad = [c for c in cfg if c not in CONFIGURATION or cfg[c] not in CONFIGURATION[c]] \
                if isinstance(cfg, dict) and cfg else ["(empty)"]
            if bad:
                raise DataError(f"{file}: field '{where}.configuration' names {bad}: expected declarations of "
                                f"{sorted(CONFIGURATION)} with their values")
            configured.append(SignRule(sign=w["sign"], grade=w["grade"], basis=str(w["basis"]),
                                       query=str(w.get("query", d.get("query", ""))), flight=w["flight"],
                                       when=dict(cfg)))
        out.append(Claim(key=key, name=d["name"], row=d["row"], column=d["column"], hover=d["hover"],
                         forward=d["forward"], rotation_dependent=bool(d.get("rotation_dependent", False)),
                         applies_to=d.get("applies_to", ""), near_zero_reference=d.get("near_zero_reference", ""),
                         argument=d["argument"], source=d["source"], hover_grade=d.get("hover_grade", ""),
                         forward_grade=d.get("forward_grade", ""), hover_basis=str(d.get("hover_basis", "")),
                         forward_basis=str(d.get("forward_basis", "")), query=str(d.get("query", "")),
                         configured=tuple(configured)))
    return out


def near_zero_fraction(name: str = "derivatives_sect3_4") -> tuple[float, str]:
    """The fraction of the reference derivative below which a derivative counts as 'close to zero', and why.

    Parameters
    ----------
    name : str
        Data-file name or path.

    Returns
    -------
    fraction, reason : float, str
        The fraction [-] and its reason (the file's ``[criteria]``).
    """
    c = load_toml(name)["criteria"]
    return float(c["near_zero_fraction"]), str(c["near_zero_reason"])


def expected_sign(claim: Claim, condition: str, rotation: float = 1.0) -> str:
    """The sign the text argues for ``condition`` (``hover`` or ``forward``), for a rotor turning ``rotation``
    (+1 counter-clockwise seen from above, as the text assumes; -1 clockwise reverses a rotation-dependent sign).

    Parameters
    ----------
    claim : Claim
        The derivative's claim.
    condition : {"hover", "forward"}
        The flight condition.
    rotation : float
        Rotor rotation [-]: +1 counter-clockwise, -1 clockwise (any negative number reverses).

    Returns
    -------
    str
        ``<0``, ``>0``, ``~0`` or ``""`` (not stated).
    """
    return sign_rule(claim, condition, rotation).sign


def sign_rule(claim: Claim, condition: str, rotation: float = 1.0, configuration: Mapping | None = None) -> SignRule:
    """The sign a derivative is held to and its grade, for a flight regime, a rotor direction and the model file's
    configuration declarations.

    The first of the claim's ``configured`` rules for ``condition`` whose declarations all match ``configuration``
    applies (the source ties the sign to that configuration); otherwise the claim's default sign and grade.

    Parameters
    ----------
    claim : Claim
        The derivative's claim.
    condition : {"hover", "forward"}
        The flight condition.
    rotation : float
        Rotor rotation [-]: +1 counter-clockwise (as the text assumes), -1 clockwise (reverses a
        rotation-dependent sign).
    configuration : mapping, optional
        The model file's ``[configuration]`` (:data:`analysis.io.modelfile.CONFIGURATION`).

    Returns
    -------
    SignRule
        Sign (rotation applied), grade, basis and question.
    """
    cfg = dict(configuration or {})
    rule = next((r for r in claim.configured if r.flight == condition
                 and all(k in cfg and cfg[k] == v for k, v in (r.when or {}).items())), None)
    if rule is None:
        rule = SignRule(sign=getattr(claim, condition), grade=getattr(claim, f"{condition}_grade"),
                        basis=getattr(claim, f"{condition}_basis"), query=claim.query, flight=condition, when={})
    s = rule.sign
    if claim.rotation_dependent and rotation < 0 and s in ("<0", ">0"):
        s = {"<0": ">0", ">0": "<0"}[s]
    return SignRule(sign=s, grade=rule.grade, basis=rule.basis, query=rule.query, flight=rule.flight, when=rule.when)


def sign_holds(value: float, expected: str, reference: float | None = None, fraction: float = 0.1) -> bool:
    """Whether ``value`` has the expected sign (``<0``, ``>0``), or for ``~0`` is below ``fraction`` of
    ``|reference|``. Raises for an empty expectation (nothing to check).

    Parameters
    ----------
    value : float
        The derivative [its unit].
    expected : {"<0", ">0", "~0"}
        The expected sign.
    reference : float, optional
        For ``~0``: the reference derivative [the unit of value].
    fraction : float
        For ``~0``: the share of ``|reference|`` below which ``|value|`` counts as zero [-].

    Returns
    -------
    bool
        Whether the expectation holds (strictly).

    Raises
    ------
    ValueError
        For a ``~0`` expectation without a reference, or any other expectation (``""``).
    """
    if expected == "<0":
        return bool(value < 0.0)
    if expected == ">0":
        return bool(value > 0.0)
    if expected == "~0":
        if reference is None:
            raise ValueError("a '~0' expectation needs the reference derivative")
        return bool(abs(value) < fraction * abs(reference))
    raise ValueError(f"no sign to check ({expected!r})")


def sign_word(value: float) -> str:
    """``+`` or ``−`` (``0`` for exactly zero) for tables.

    Parameters
    ----------
    value : float
        The number [any unit].

    Returns
    -------
    str
        ``"+"``, ``"−"`` (U+2212) or ``"0"``.
    """
    return "+" if value > 0 else ("−" if value < 0 else "0")


# --------------------------------------------------------------------------------------------- normalised derivatives
def normalised_unit(key: str, length: str = "m") -> str:
    """Unit of a normalised derivative (the A or B entry): ``1/s`` for X_u/m, ``rad/(m s)`` for M_u/I_yy, ...

    Parameters
    ----------
    key : str
        ``Xu`` or ``Z_theta_c`` style.
    length : str
        Length unit of the model (``m`` or ``ft``).

    Returns
    -------
    str
        The unit: per velocity ``1/s`` (force) or ``rad/(<length> s)`` (moment); per rate ``<length>/s/rad`` or
        ``1/s``; per attitude and per control ``<length>/s^2/rad`` or ``1/s^2``.
    """
    row, col = (key.split("_", 1) if "_" in key else (key[0], key[1:]))
    force = row in ("X", "Y", "Z")
    if "_" in key:                                     # per rad of control
        return f"{length}/s^2/rad" if force else "1/s^2"
    if col in _VELOCITY_STATES:
        return "1/s" if force else f"rad/({length} s)"
    if col in ("p", "q", "r"):
        return f"{length}/s/rad" if force else "1/s"
    return f"{length}/s^2/rad" if force else "1/s^2"


def _length_scale(key: str, to_ft: bool) -> float:
    """Factor converting an SI normalised derivative to feet (``1`` when the unit has no length)."""
    if not to_ft:
        return 1.0
    row, col = (key.split("_", 1) if "_" in key else (key[0], key[1:]))
    force = row in ("X", "Y", "Z")
    if "_" in key:
        return 1.0 / FT if force else 1.0
    if col in _VELOCITY_STATES:
        return 1.0 if force else FT
    if col in ("p", "q", "r"):
        return 1.0 / FT if force else 1.0
    return 1.0 / FT if force else 1.0


def normalised_derivative(A: np.ndarray, B: np.ndarray | None, states: Sequence[str], inputs: Sequence[str],
                          key: str) -> float | None:
    """The A (or B) entry of a published model that holds a normalised derivative, or None if the model lacks
    the state, the input or B. Valid for the entries without gravity, kinematic or velocity terms (all the
    derivatives of Sect. 3.4); for the roll and yaw rows it is the published entry, which with a product of
    inertia mixes L and N.

    Parameters
    ----------
    A : ndarray, shape (n, n)
        State matrix [the model's units].
    B : ndarray, shape (n, m) or None
        Input matrix [the model's units].
    states, inputs : sequence of str
        Names of the model's states and inputs.
    key : str
        ``Xu`` or ``Z_theta_c`` style.

    Returns
    -------
    float or None
        The entry [the model's unit of it, :func:`normalised_unit`].

    Raises
    ------
    KeyError
        When the key's row is not a force or moment symbol.
    """
    states = list(states)
    row, col = (key.split("_", 1) if "_" in key else (key[0], key[1:]))
    r = STATE_OF_ROW[row]
    if r not in states:
        return None
    if "_" in key:
        if B is None or col not in list(inputs):
            return None
        return float(B[states.index(r), list(inputs).index(col)])
    if col not in states:
        return None
    return float(A[states.index(r), states.index(col)])


def published_derivative(model, key: str) -> float | None:
    """:func:`normalised_derivative` of an :class:`analysis.io.LinearModel` (B may be None).

    Parameters
    ----------
    model : LinearModel
        A published model (any object with ``A``, ``states``, ``inputs`` and optionally ``B``).
    key : str
        ``Xu`` or ``Z_theta_c`` style.

    Returns
    -------
    float or None
        The entry [the model's unit], or None when the model lacks it.
    """
    return normalised_derivative(model.A, getattr(model, "B", None), model.states, model.inputs, key)


def model_normalised(derivs, key: str, to_ft: bool = False) -> float:
    """Normalised derivative ``(J^-1 D)[i, j]`` of :class:`analysis.helicopter.dimensional.Derivatives` (the A or B entry
    without rigid-body terms) in SI, or converted to feet (``to_ft``) for comparison with a published model.

    Parameters
    ----------
    derivs : analysis.helicopter.dimensional.Derivatives
        Dimensional derivatives of an 8-state model.
    key : str
        A name of :meth:`~analysis.helicopter.dimensional.Derivatives.names`.
    to_ft : bool
        Convert the length unit from m to ft.

    Returns
    -------
    float
        The normalised derivative [:func:`normalised_unit` with length ``m``, or ``ft`` with ``to_ft``].

    Raises
    ------
    KeyError
        For an unknown name.
    """
    Ji = derivs.inertia.inverse()
    N, NB = Ji @ derivs.D, Ji @ derivs.DB
    for nm, i, j, ctl in derivs.names():
        if nm == key:
            return float((NB if ctl else N)[i, j]) * _length_scale(key, to_ft)
    raise KeyError(f"no derivative {key!r}")


# --------------------------------------------------------------------------------------------- build-up
#: Component switches of :class:`analysis.helicopter.xcell.Params` that remove one component each.
COMPONENT_OFF = {
    "fuselage": {"k_fus": 0.0},
    "horizontal tail": {"k_ht": 0.0},
    "vertical fin": {"k_vf": 0.0},
    "tail rotor": {"k_tr": 0.0},
}

#: Configurations of the build-up: name -> parameter changes [SI] (see ``analysis/data/xcell60.toml``).
BUILDUP = {
    "complete": {},
    "main rotor alone": {"k_fus": 0.0, "k_ht": 0.0, "k_vf": 0.0, "k_tr": 0.0},
    "without fuselage": COMPONENT_OFF["fuselage"],
    "without horizontal tail": COMPONENT_OFF["horizontal tail"],
    "without vertical fin": COMPONENT_OFF["vertical fin"],
    "without tail rotor": COMPONENT_OFF["tail rotor"],
}


def buildup(trim, heli, configs: Mapping[str, Mapping[str, float]], keys: Sequence[str]) -> dict:
    """Derivatives of ``heli`` changed by each configuration, linearized at one operating point.

    Each configuration's model is linearized (:func:`analysis.helicopter.linmodel.linearize_trim`) at the state and controls
    of ``trim`` (a trim of the complete helicopter): the derivatives of the forces and moments there, with the
    component removed or changed. Not re-trimming keeps every configuration at the same flow condition, so the
    difference of two configurations is the removed component's own contribution (it need not be able to trim:
    without a tail rotor nothing balances the torque).

    Parameters
    ----------
    trim : analysis.helicopter.trim.TrimResult
        A trim of the complete helicopter.
    heli : analysis.helicopter.xcell.Helicopter
        The complete helicopter.
    configs : mapping of str to mapping of str to float
        Configuration name -> parameter changes [SI] (e.g. :data:`BUILDUP`).
    keys : sequence of str
        The derivatives to tabulate (names of :class:`analysis.helicopter.dimensional.Derivatives`).

    Returns
    -------
    dict
        ``{config: {key: dimensional derivative [SI]}}`` and ``{config: Derivatives}`` under ``"_derivs"``.
    """
    out, raw = {}, {}
    for name, changes in configs.items():
        h = heli.with_params(**changes) if changes else heli
        d = linearize_trim(trim, h).derivatives()
        raw[name] = d
        out[name] = {k: d[k] for k in keys}
    out["_derivs"] = raw
    return out


def contributions(table: Mapping, keys: Sequence[str], complete: str = "complete") -> dict:
    """Each component's contribution ``complete - without <component>`` per derivative, and the main rotor's
    (its configuration alone), from a :func:`buildup` of :data:`BUILDUP`.

    Parameters
    ----------
    table : mapping
        The result of :func:`buildup` over :data:`BUILDUP`.
    keys : sequence of str
        The derivatives.
    complete : str
        The configuration of the complete helicopter.

    Returns
    -------
    dict
        ``{component: {key: contribution [SI]}}`` for the main rotor and each of :data:`COMPONENT_OFF`.
    """
    out = {"main rotor": {k: table["main rotor alone"][k] for k in keys}}
    for comp in COMPONENT_OFF:
        out[comp] = {k: table[complete][k] - table[f"without {comp}"][k] for k in keys}
    return out


# --------------------------------------------------------------------------------------------- flapping, eqs. 3.21-3.24
def flapping_gains(full, wrt: Sequence[str] = ("q", "p")) -> dict:
    """Quasi-static tip-path-plane response of a full linear model (rotor states kept,
    :func:`analysis.helicopter.linmodel.linearize_full`) to the states ``wrt``: ``d(a1, b1)/dx = -A_ff^-1 A_fx`` with the
    flapping rows set steady at constant rotor speed.

    Parameters
    ----------
    full : analysis.helicopter.linmodel.LinearizedModel
        A linear model with the flapping states ``a1`` and ``b1``.
    wrt : sequence of str
        The states whose effect on the tilts is wanted.

    Returns
    -------
    dict
        ``{("a1", x): value, ("b1", x): value}`` [rad per unit of x: rad/(rad/s) = s for body rates].
    """
    f = [full.index("a1"), full.index("b1")]
    Aff = full.A[np.ix_(f, f)]
    out = {}
    for x in wrt:
        g = -np.linalg.solve(Aff, full.A[f, full.index(x)])
        out[("a1", x)], out[("b1", x)] = float(g[0]), float(g[1])
    return out


def lag_time(gamma: float, Omega: float) -> float:
    """Time lag between fuselage and rotor tilt at a constant body rate, ``16/(gamma Omega)`` [s] (Sect. 3.4).

    Parameters
    ----------
    gamma : float
        Lock number [-].
    Omega : float
        Rotor speed [rad/s].

    Returns
    -------
    float
        The lag [s].
    """
    return 16.0 / (gamma * Omega)


def rate_flapping_formulas(gamma: float, Omega: float, rotation: float = 1.0) -> dict:
    """Eqs. (3.21)-(3.24) as this project reads them, in the model's flapping variables [s]:
    ``a1`` (longitudinal tilt, aft positive) for the text's beta_1c and ``b1`` (lateral tilt, to starboard
    positive) for beta_1s, for a counter-clockwise rotor (``rotation`` = +1); a clockwise rotor reverses the
    cross terms (3.23)-(3.24):

    ``a1/q = -16/(gamma Omega)`` (3.21), ``b1/p = -16/(gamma Omega)`` (3.22), ``b1/q = -rotation/Omega`` (3.23),
    ``a1/p = rotation/Omega`` (3.24).

    Parameters
    ----------
    gamma : float
        Lock number [-].
    Omega : float
        Rotor speed [rad/s].
    rotation : float
        +1 counter-clockwise seen from above, -1 clockwise [-].

    Returns
    -------
    dict
        ``{(tilt, rate): gain}`` for ``("a1", "q")``, ``("b1", "p")``, ``("b1", "q")``, ``("a1", "p")`` [s].
    """
    lag = lag_time(gamma, Omega)
    return {("a1", "q"): -lag, ("b1", "p"): -lag, ("b1", "q"): -rotation / Omega, ("a1", "p"): rotation / Omega}


def hub_moment_per_tilt(K_beta: float, T: float, h: float) -> float:
    """Moment about the c.g. per radian of tip-path-plane tilt: hub spring plus thrust tilt, ``K_beta + T h``
    [N m/rad].

    Parameters
    ----------
    K_beta : float
        Hub torsional stiffness [N m/rad].
    T : float
        Rotor thrust [N].
    h : float
        Hub height above the c.g. [m].

    Returns
    -------
    float
        The moment per tilt [N m/rad].
    """
    return K_beta + T * h


def rate_derivatives_from_flapping(gains: Mapping, k_tilt: float) -> dict:
    """Mq, Lp, Mp, Lq [N m s/rad] implied by the flapping response alone: moment per tilt times tilt per rate
    (pitch moment from a1, roll moment from b1, both positive nose-up / right roll for a positive tilt).

    Parameters
    ----------
    gains : mapping
        ``{(tilt, rate): gain}`` [s] (:func:`flapping_gains` or :func:`rate_flapping_formulas`) with the four
        pairs of a1, b1 and q, p.
    k_tilt : float
        Moment per tilt [N m/rad] (:func:`hub_moment_per_tilt`).

    Returns
    -------
    dict of str to float
        ``Mq``, ``Lp``, ``Mp``, ``Lq`` [N m s/rad].
    """
    return {"Mq": k_tilt * gains[("a1", "q")], "Lp": k_tilt * gains[("b1", "p")],
            "Mp": k_tilt * gains[("a1", "p")], "Lq": k_tilt * gains[("b1", "q")]}

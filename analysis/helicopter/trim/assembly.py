"""A trim problem against a helicopter: the state and inputs from the trim variables, and the residual."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.helicopter.trim.problems import CONDITION_VARIABLES, TrimProblem

__all__ = ["declaration", "earth_from_body", "assemble", "residual_function"]


def declaration(problem: TrimProblem, heli=None) -> dict:
    """What a declared problem sets, finds and drives to zero, for the report's version of Table 3.1.

    Parameters
    ----------
    problem : TrimProblem
        The declaration.
    heli : analysis.helicopter.xcell.Helicopter, optional
        The model whose rotor-state closure the trim adds.

    Returns
    -------
    dict
        ``variables`` and ``targets`` (the problem's own, in order), ``prescribed`` (the flight condition and the
        fixed values, as ``name = value`` strings [SI]), and with ``heli`` the closure's ``closure_variables``
        and ``closure_targets``.
    """
    c = problem.condition
    names = set(problem.variable_names)
    pres = [] if "V" in names else [f"V = {c.V:g} m/s"]
    for k in ("gamma_v", "gamma_h"):
        if k not in names:
            pres.append(f"{k} = {getattr(c, k):g} rad")
    if "turn_rate" not in names:
        pres.append(f"turn rate = {c.turn_rate:g} rad/s")
    pres += [f"{k} = {v:g}" for k, v in c.fixed]
    if not c.engine_on:
        pres.append("engine off")
    out = {"variables": list(problem.variable_names), "targets": list(problem.targets), "prescribed": pres}
    if heli is not None:
        lay = _layout(problem, heli)
        out["closure_variables"] = lay.names[lay.n_problem:]
        out["closure_targets"] = [t for t in lay.targets if t not in problem.targets]
        if not c.engine_on and "Omega" not in lay.names:
            out["prescribed"].append("Omega = its default (nominal) value")
    return out


def _body_from_earth(phi: float, theta: float, psi: float, vec) -> tuple[float, float, float]:
    """Earth-axes (north, east, down) vector expressed in body axes (3-2-1 Euler angles)."""
    sphi, cphi = math.sin(phi), math.cos(phi)
    sth, cth = math.sin(theta), math.cos(theta)
    sps, cps = math.sin(psi), math.cos(psi)
    x, y, z = vec
    bx = cth * cps * x + cth * sps * y - sth * z
    by = (sphi * sth * cps - cphi * sps) * x + (sphi * sth * sps + cphi * cps) * y + sphi * cth * z
    bz = (cphi * sth * cps + sphi * sps) * x + (cphi * sth * sps - sphi * cps) * y + cphi * cth * z
    return bx, by, bz


def earth_from_body(phi: float, theta: float, psi: float, vec) -> tuple[float, float, float]:
    """Body-axes vector expressed in earth axes (north, east, down), the inverse of the rotation used by
    :func:`assemble` (3-2-1 Euler angles) [unit of ``vec``].

    Parameters
    ----------
    phi, theta, psi : float
        Euler roll, pitch and yaw angles [rad].
    vec : sequence of 3 float
        The vector in body axes (x forward, y starboard, z down) [any unit].

    Returns
    -------
    n, e, d : float
        Its north, east and down components [unit of ``vec``].
    """
    sphi, cphi = math.sin(phi), math.cos(phi)
    sth, cth = math.sin(theta), math.cos(theta)
    sps, cps = math.sin(psi), math.cos(psi)
    x, y, z = vec
    n = cth * cps * x + (sphi * sth * cps - cphi * sps) * y + (cphi * sth * cps + sphi * sps) * z
    e = cth * sps * x + (sphi * sth * sps + cphi * cps) * y + (cphi * sth * sps - sphi * cps) * z
    d = -sth * x + sphi * cth * y + cphi * cth * z
    return n, e, d


@dataclass
class _Layout:
    names: list          # all trim variables (problem's, then the closure's)
    steps: np.ndarray
    guess: np.ndarray
    targets: list        # all targets
    target_idx: list     # indices into the state derivative
    n_problem: int       # number of the problem's own variables


def _layout(problem: TrimProblem, heli) -> _Layout:
    states, inputs = list(heli.states), list(heli.inputs)
    names = [v.name for v in problem.variables]
    steps = [v.step for v in problem.variables]
    guess = [v.guess for v in problem.variables]
    targets = list(problem.targets)
    for st, tg, h, g0 in heli.closure(problem.condition.engine_on):
        if st not in names:
            names.append(st)
            steps.append(h)
            guess.append(g0)
        if tg not in targets:
            targets.append(tg)
    for n in names:
        if n not in states and n not in inputs and n not in CONDITION_VARIABLES:
            raise ValueError(f"trim problem {problem.name!r}: unknown trim variable {n!r}; expected a state "
                             f"{states}, an input {inputs} or one of {list(CONDITION_VARIABLES)}")
    idx = []
    for t in targets:
        base = t[:-4] if t.endswith("_dot") else None
        if base not in states:
            raise ValueError(f"trim problem {problem.name!r}: target {t!r} must be '<state>_dot' with a state of "
                             f"{states}")
        idx.append(states.index(base))
    if len(names) != len(targets):
        raise ValueError(f"trim problem {problem.name!r}: {len(names)} variables {names} but {len(targets)} "
                         f"targets {targets}; a Newton trim needs as many of each")
    return _Layout(names, np.array(steps, float), np.array(guess, float), targets, idx, len(problem.variables))


def assemble(problem: TrimProblem, heli, values: Sequence[float], layout: _Layout | None = None):
    """State X and input U for given trim-variable values: attitude, flight path and turn rate fix u, v, w, p, q, r.

    A trim variable named in :data:`CONDITION_VARIABLES` (``gamma_v``, ``gamma_h``, ``turn_rate``, ``V``) overrides
    the flight condition's value.

    Parameters
    ----------
    problem : TrimProblem
        The declaration.
    heli : object
        Has ``states``, ``inputs``, ``default_state()``, ``closure(engine_on)``.
    values : sequence of float
        Trim variables in the order of the problem's variables followed by the closure's [unit of each: rad,
        rad/s, m/s].
    layout : optional
        The variable layout computed once by the trim (private); by default computed here.

    Returns
    -------
    X, U : ndarray
        State (model order) and inputs [SI: m/s, rad/s, rad]; the body velocities and rates from the airspeed,
        flight-path angles, turn rate and attitude, the other states from ``heli.default_state()``.

    Raises
    ------
    ValueError
        For a variable that is neither a state, an input nor a condition variable, or a problem whose counts of
        variables and targets differ.
    """
    lay = layout or _layout(problem, heli)
    states, inputs = list(heli.states), list(heli.inputs)
    X = heli.default_state()
    U = np.zeros(len(inputs))
    cond = problem.condition
    path = {"gamma_v": cond.gamma_v, "gamma_h": cond.gamma_h, "turn_rate": cond.turn_rate, "V": cond.V}
    for name, val in list(cond.fixed) + list(zip(lay.names, values)):
        if name in inputs:
            U[inputs.index(name)] = val
        elif name in states:
            X[states.index(name)] = val
        elif name in path:
            path[name] = val
        else:
            raise ValueError(f"unknown variable {name!r}")
    phi, theta, psi = X[states.index("phi")], X[states.index("theta")], X[states.index("psi")]
    V, gv, gh = path["V"], path["gamma_v"], path["gamma_h"]
    ve = (V * math.cos(gv) * math.cos(psi + gh), V * math.cos(gv) * math.sin(psi + gh), -V * math.sin(gv))
    X[states.index("u")], X[states.index("v")], X[states.index("w")] = _body_from_earth(phi, theta, psi, ve)
    pr = path["turn_rate"]
    X[states.index("p")] = -pr * math.sin(theta)
    X[states.index("q")] = pr * math.sin(phi) * math.cos(theta)
    X[states.index("r")] = pr * math.cos(phi) * math.cos(theta)
    return X, U


def residual_function(problem: TrimProblem, heli):
    """The trim residual ``Y(values)`` (the targets, zero at trim) with the variable layout.

    Parameters
    ----------
    problem : TrimProblem
        The declaration.
    heli : object
        The model (``f``, ``states``, ``inputs``, ``default_state()``, ``closure(engine_on)``).

    Returns
    -------
    residual : callable
        ``residual(values) -> ndarray`` of the targets [m/s^2, rad/s^2, ...].
    names : list of str
        All trim variables (problem's then closure's).
    steps, guess : ndarray
        Perturbation steps and default initial guess [unit of each variable].
    targets : list of str
        The targets (problem's then closure's), as ``<state>_dot``.

    Raises
    ------
    ValueError
        For an unknown variable or target, or unequal counts of variables and targets.
    """
    lay = _layout(problem, heli)
    residual = _residual(problem, heli, lay)
    return residual, lay.names, lay.steps, lay.guess, lay.targets


def _residual(problem: TrimProblem, heli, lay: _Layout):
    engine_on = problem.condition.engine_on
    idx = lay.target_idx

    def residual(values):
        X, U = assemble(problem, heli, values, lay)
        xd = heli.f(X, U, engine_on)
        return xd[idx]

    return residual



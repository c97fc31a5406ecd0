"""The resultant force of a trimmed turn: its tilt, its lean in the body, the load factor, the Euler-rate error."""

from __future__ import annotations

import math
from dataclasses import dataclass

from analysis.helicopter.trim.assembly import earth_from_body
from analysis.helicopter.trim.solve import TrimResult

__all__ = ["TurnForce", "turn_force"]


@dataclass(frozen=True)
class TurnForce:
    """The aerodynamic resultant of a trim and the attitude rates the trim implies.

    Attributes
    ----------
    tilt : float
        Tilt of the resultant from the vertical, in earth axes, ``atan2(F_east, -F_down)`` [rad]; a level turn has
        ``tan(tilt) = V psi' / g``.
    lean : float
        Its direction in the body's y-z plane, ``atan2(F_y, -F_z)`` [rad].
    load_factor : float
        ``n = sqrt(F_x^2 + F_y^2 + F_z^2) / W`` [-]; a level turn has ``n = 1 / cos(tilt)``.
    euler_rate_error : float
        ``max(abs(phi'), abs(theta'), abs(psi' - turn rate))`` of the state derivative at the trim [rad/s].
    """

    tilt: float
    lean: float
    load_factor: float
    euler_rate_error: float

    def to_record(self) -> dict:
        """The fields by name."""
        return dict(self.__dict__)


def turn_force(result: TrimResult, heli) -> TurnForce:
    """The resultant force of a trim (``outputs["F_body"]`` [N]) and its Euler-rate error.

    Parameters
    ----------
    result : TrimResult
        A trim (a coordinated turn, or any: wings level the tilt is that of the hover's side force).
    heli : object
        The model it was trimmed on (``f``, ``states``, ``params.weight`` [N]).

    Returns
    -------
    TurnForce
        Tilt and lean [rad], load factor [-], Euler-rate error [rad/s].
    """
    F = result.outputs["F_body"]
    _, Fe, Fd = earth_from_body(result.value("phi"), result.values["theta"], result.X[8], F)
    xd = heli.f(result.X, result.U)
    i = {n: heli.states.index(n) for n in ("phi", "theta", "psi")}
    err = max(abs(xd[i["phi"]]), abs(xd[i["theta"]]), abs(xd[i["psi"]] - result.turn_rate))
    return TurnForce(math.atan2(Fe, -Fd), math.atan2(F[1], -F[2]),
                     math.sqrt(F[0] ** 2 + F[1] ** 2 + F[2] ** 2) / heli.params.weight, err)

"""Declared units of a model file, converted to the units the review works in by one diagonal scaling.

A model file may give its attitudes in [deg], its rates in [deg/s], its velocities in [kt] and its inputs in
[deg], [%] or [in]. The review works in [rad], [rad/s] and the velocity and length units of the file's unit
system ([ft/s], [ft] or [m/s], [m]) and a fraction [-] for [%]. With ``x = S x'`` read the other way round, the
working states are ``x_w = S x_f`` (``S = diag(s_i)``, ``s_i`` the factor from state ``i``'s file unit to its
working unit), the working inputs ``u_w = T u_f`` and the working outputs ``y_w = O y_f``, so that

    A_w = S A_f S^-1,   B_w = S B_f T^-1,   C_w = O C_f S^-1,   D_w = O D_f T^-1,

entry by entry ``M_w[i, j] = (l_i / r_j) M_f[i, j]`` (``l`` the row factors, ``r`` the column factors): every
entry, and its accuracy, scales by one factor (:meth:`UnitConversion.factor`). Eigenvalues are unchanged by the
similarity transform; the entries the review judges (gravity terms, kinematic terms, derivative signs) are the
working ones. The file's own matrices and units are kept in the record for display.

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook, eq. (3.8): the states
   ``u w q theta v p r phi`` in body axes (velocities, rates [rad/s], Euler angles [rad]), the form A of
   eqs. (3.10)-(3.13) is written in.
.. [2] B. N. Taylor and A. Thompson, "Guide for the Use of the International System of Units (SI)", NIST Special
   Publication 811, 2008 edition, Appendix B: the knot (1852 m per hour), the foot and the inch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from analysis.base.units import FT, INCH, KNOT, UNIT_SYSTEMS
from analysis.io.records import DataError

__all__ = ["STATE_UNITS", "INPUT_UNITS", "UnitConversion", "working_unit", "unit_conversion"]

#: Units a rigid-body state of eq. (3.8) may be given in, by kind (the velocity's ``ft/s`` or ``m/s`` must be the
#: file's unit system's; ``kt`` is converted to it).
STATE_UNITS = {"velocity": ("ft/s", "m/s", "kt"), "rate": ("rad/s", "deg/s"), "angle": ("rad", "deg")}
#: Units an input (a column of B) may be given in: control angles [rad] or [deg], a share of travel [%] or a
#: fraction [-], a stick or pedal travel [in], [ft] or [m].
INPUT_UNITS = ("rad", "deg", "%", "-", "in", "ft", "m")

_DEG = math.pi / 180.0


def working_unit(unit: str, system: str) -> tuple[str, float] | None:
    """The unit the review works in for a file's unit, and the factor to it.

    Parameters
    ----------
    unit : str
        A unit as a model file writes it (``"deg/s"``, ``"kt"``, ``"%"``).
    system : {"ft-slug", "SI"}
        The file's unit system (:data:`analysis.base.units.UNIT_SYSTEMS`): the velocity and length units a [kt]
        or an [in] becomes.

    Returns
    -------
    (str, float) or None
        The working unit and the factor ``s`` [working unit per file unit] (``("rad/s", pi/180)`` for
        ``"deg/s"``; ``("ft/s", 1852/3600/0.3048)`` for ``"kt"`` in ft-slug); None for a unit outside the table
        (kept as it is where the file is free to choose, refused where it is not).
    """
    vel, length = UNIT_SYSTEMS[system]["velocity"], UNIT_SYSTEMS[system]["length"]
    to_m = {"m": 1.0, "ft": FT}[length]  # [m] per working length unit
    table = {"rad": ("rad", 1.0), "deg": ("rad", _DEG), "rad/s": ("rad/s", 1.0), "deg/s": ("rad/s", _DEG),
             "m/s": (vel, 1.0 / to_m), "ft/s": (vel, FT / to_m), "kt": (vel, KNOT / to_m),
             "%": ("-", 0.01), "-": ("-", 1.0),
             "m": (length, 1.0 / to_m), "ft": (length, FT / to_m), "in": (length, INCH / to_m)}
    return table.get(unit)


@dataclass(frozen=True)
class UnitConversion:
    """How a model file's units were converted to the review's: the diagonal scalings and the file's own matrices.

    Attributes
    ----------
    system : str
        The unit system, ``"ft-slug"`` or ``"SI"``.
    states, inputs, outputs : tuple of str
        The names.
    file_state_units, file_input_units, file_output_units : tuple of str
        The units as the file declares them.
    state_units, input_units, output_units : tuple of str
        The units the review works in.
    S, T, O : ndarray
        Factor of each state, input and output from its file unit to its working unit [working per file unit]:
        the diagonals of ``S``, ``T`` and ``O``.
    file_matrices : dict of ndarray
        The file's own ``A``, ``B``, ``C``, ``D`` [file units], as read.
    """

    system: str
    states: tuple
    inputs: tuple
    outputs: tuple
    file_state_units: tuple
    file_input_units: tuple
    file_output_units: tuple
    state_units: tuple
    input_units: tuple
    output_units: tuple
    S: np.ndarray
    T: np.ndarray
    O: np.ndarray
    file_matrices: dict = field(default_factory=dict)

    @property
    def converted(self) -> bool:
        """Whether any state, input or output changes unit (or factor)."""
        return any(np.any(v != 1.0) for v in (self.S, self.T, self.O))

    def factor(self, which: str) -> np.ndarray:
        """The factor of every entry of a matrix, file to working units: ``M_w = factor * M_f`` entry by entry.

        Parameters
        ----------
        which : {"A", "B", "C", "D"}
            The matrix.

        Returns
        -------
        ndarray
            ``l_i / r_j`` [working unit of the entry per file unit of the entry]: ``S_i/S_j`` for A,
            ``S_i/T_j`` for B, ``O_i/S_j`` for C, ``O_i/T_j`` for D.
        """
        rows, cols = {"A": (self.S, self.S), "B": (self.S, self.T), "C": (self.O, self.S),
                      "D": (self.O, self.T)}[which]
        return np.asarray(rows, float)[:, None] / np.asarray(cols, float)[None, :]

    def changes(self) -> list[tuple[str, list, str, str]]:
        """What was converted, grouped by unit: ``[(kind, names, file unit, working unit)]``.

        Returns
        -------
        list of (str, list of str, str, str)
            ``kind`` is ``"states"``, ``"inputs"`` or ``"outputs"``; one row per pair of units, names in the
            file's order.
        """
        out = []
        for kind, names, fu, wu, f in (("states", self.states, self.file_state_units, self.state_units, self.S),
                                       ("inputs", self.inputs, self.file_input_units, self.input_units, self.T),
                                       ("outputs", self.outputs, self.file_output_units, self.output_units, self.O)):
            groups: dict = {}
            for s, a, b, x in zip(names, fu, wu, f):
                if a != b or x != 1.0:
                    groups.setdefault((a, b), []).append(s)
            out += [(kind, v, a, b) for (a, b), v in groups.items()]
        return out

    def summary(self) -> str:
        """The conversion in one sentence, e.g. ``"states converted: theta, phi [deg -> rad], p, q, r [deg/s ->
        rad/s]; A' = S A S^-1"`` (``""`` when nothing was converted).

        Returns
        -------
        str
            The sentence, with the scaled matrices named.
        """
        if not self.converted:
            return ""
        parts = []
        for kind in ("states", "inputs", "outputs"):
            rows = [f"{', '.join(v)} [{a} -> {b}]" for k, v, a, b in self.changes() if k == kind]
            if rows:
                parts.append(f"{kind} converted: {', '.join(rows)}")
        eqs = []
        s, t, o = (np.any(v != 1.0) for v in (self.S, self.T, self.O))
        eqs.append("A' = S A S^-1" if s else "")
        if self.inputs:
            eqs.append(f"B' = {'S ' if s else ''}B{' T^-1' if t else ''}" if s or t else "")
        if self.outputs:
            eqs.append(f"C' = {'O ' if o else ''}C{' S^-1' if s else ''}" if s or o else "")
        return "; ".join(parts + [e for e in eqs if e])


def unit_conversion(states, state_units, inputs, input_units, outputs, output_units, kinds: dict, system: str,
                    file) -> UnitConversion:
    """The conversion of a model file's declared units, validated (the file's matrices are added by the caller).

    Parameters
    ----------
    states, inputs, outputs : list of str
        The names.
    state_units, input_units, output_units : list of str
        The units the file declares, one per name.
    kinds : dict of str to str
        Kind of each rigid-body state (``{"u": "velocity", "q": "rate", "theta": "angle", ...}``); a state not in
        it is an extra state, whose unit is converted when it is in :func:`working_unit`'s table and kept as
        given otherwise (flapping [rad], rotor speed [rpm] ...). Outputs likewise.
    system : {"ft-slug", "SI"}
        The file's unit system.
    file : str
        The file, named in every error.

    Returns
    -------
    UnitConversion
        With empty ``file_matrices``.

    Raises
    ------
    DataError
        For a rigid-body state whose unit is not one of its kind (:data:`STATE_UNITS`), a velocity in the other
        unit system's unit, or an input unit outside :data:`INPUT_UNITS`: naming the file, the field, the name and
        the units expected.
    """
    vel = UNIT_SYSTEMS[system]["velocity"]

    def one(name, unit, field_, allowed):
        w = working_unit(unit, system)
        if allowed is not None and (unit not in allowed or w is None):
            raise DataError(f"{file}: field '{field_}' unit of {name!r} is {unit!r}; expected one of "
                            f"{list(allowed)}")
        return w or (unit, 1.0)

    su, S = [], []
    for s, u in zip(states, state_units):
        kind = kinds.get(s)
        allowed = None
        if kind is not None:
            allowed = tuple(a for a in STATE_UNITS[kind] if kind != "velocity" or a in (vel, "kt"))
        try:
            w, f = one(s, u, "model.state_units", allowed)
        except DataError as exc:
            raise DataError(f"{exc} (the {kind} state {s!r} of eq. (3.8)" +
                            (f", unit system {system}" if kind == "velocity" else "") + ")") from None
        su.append(w)
        S.append(f)
    iu, T = [], []
    for s, u in zip(inputs, input_units):
        w, f = one(s, u, "model.input_units", INPUT_UNITS)
        iu.append(w)
        T.append(f)
    ou, O = [], []
    for s, u in zip(outputs, output_units):
        w, f = one(s, u, "model.output_units", None)
        ou.append(w)
        O.append(f)
    return UnitConversion(system=system, states=tuple(states), inputs=tuple(inputs), outputs=tuple(outputs),
                          file_state_units=tuple(state_units), file_input_units=tuple(input_units),
                          file_output_units=tuple(output_units), state_units=tuple(su), input_units=tuple(iu),
                          output_units=tuple(ou), S=np.array(S, float), T=np.array(T, float),
                          O=np.array(O, float))

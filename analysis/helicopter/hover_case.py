"""Nonlinear longitudinal hover model of the Sect. 3.3 case study, x' = A(x, u) x + B(x, u) u, eq. (3.16).

The source states no units for the model (it quotes its ref. [9]); every number here is in those unstated units,
written ``[unstated]`` below.

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook, Sect. 3.3: the
   longitudinal hover case study, eqs. (3.16)-(3.19) (model, equilibrium, Taylor expansion, linear model).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from analysis.io import DataError, load_toml, matrix_field, published_values

__all__ = ["STATES", "INPUTS", "OUTPUTS", "PARAMETERS", "FACTORS", "A_LAYOUT", "B_LAYOUT", "KINEMATIC",
           "Parameter", "HoverCaseModel", "load_hover_case"]

#: State, input and output names, eq. (3.16): x = [x1, x2, x3, x4, theta, q], u = [B1, theta_o], y = [theta, x4].
STATES = ("x1", "x2", "x3", "x4", "theta", "q")
INPUTS = ("B1", "theta_o")
OUTPUTS = ("theta", "x4")

#: The fifteen parameter polynomials listed after eq. (3.16).
PARAMETERS = ("x_u", "x_w", "x_q", "x_theta_o", "x_B1", "z_u", "z_w", "z_q", "z_theta_o", "z_B1",
              "m_u", "m_w", "m_q", "m_theta_o", "m_B1")

#: Factors multiplying a parameter's polynomial in theta_o: value and partial derivatives with respect to
#: (theta, B1), as functions of (theta, B1).
FACTORS = {
    "1": (lambda th, b1: 1.0, lambda th, b1: (0.0, 0.0)),
    "-(theta - B1)": (lambda th, b1: -(th - b1), lambda th, b1: (-1.0, 1.0)),
    "B1": (lambda th, b1: b1, lambda th, b1: (0.0, 1.0)),
}

#: Layout of A(x, u) in eq. (3.16): (row, column) -> parameter name, 0-based; "-w_c" is minus the constant w_c.
A_LAYOUT = {
    (1, 1): "x_u", (1, 3): "x_w", (1, 4): "-w_c", (1, 5): "x_q",
    (3, 1): "z_u", (3, 3): "z_w", (3, 5): "z_q",
    (5, 1): "m_u", (5, 3): "m_w", (5, 5): "m_q",
}
#: The kinematic ones of A: x1' = x2, x3' = x4, theta' = q.
KINEMATIC = ((0, 1), (2, 3), (4, 5))
#: Layout of B(x, u) in eq. (3.16): (row, column) -> parameter name, 0-based.
B_LAYOUT = {
    (1, 0): "x_B1", (1, 1): "x_theta_o",
    (3, 0): "z_B1", (3, 1): "z_theta_o",
    (5, 0): "m_B1", (5, 1): "m_theta_o",
}

_I_THETA = STATES.index("theta")
_I_B1 = INPUTS.index("B1")
_I_THO = INPUTS.index("theta_o")


@dataclass(frozen=True)
class Parameter:
    """One parameter of eq. (3.16): ``factor(theta, B1) * (c2 theta_o^2 + c1 theta_o + c0)``.

    Attributes
    ----------
    name : str
        Parameter name (``x_u``, ``m_B1``...).
    coefficients : tuple of float
        ``(c2, c1, c0)``, highest power first [unstated].
    factor : str
        Key of :data:`FACTORS`.
    source : str
        Citation.
    interpretation : str
        How a garbled printed form was read (empty when the extraction is clean).
    """

    name: str
    coefficients: tuple
    factor: str
    source: str
    interpretation: str = ""

    def polynomial(self, theta_o: float) -> float:
        """The polynomial part at ``theta_o``.

        Parameters
        ----------
        theta_o : float
            Collective [unstated].

        Returns
        -------
        float
            ``c2 theta_o^2 + c1 theta_o + c0`` [unstated].
        """
        return float(np.polyval(self.coefficients, theta_o))

    def polynomial_derivative(self, theta_o: float) -> float:
        """d(polynomial)/d(theta_o) at ``theta_o``.

        Parameters
        ----------
        theta_o : float
            Collective [unstated].

        Returns
        -------
        float
            ``2 c2 theta_o + c1`` [unstated].
        """
        return float(np.polyval(np.polyder(self.coefficients), theta_o))

    def value(self, theta: float, B1: float, theta_o: float) -> float:
        """The parameter at pitch attitude ``theta``, cyclic ``B1`` and collective ``theta_o``.

        Parameters
        ----------
        theta, B1, theta_o : float
            Pitch attitude, cyclic and collective [unstated].

        Returns
        -------
        float
            ``factor(theta, B1) * polynomial(theta_o)`` [unstated].
        """
        return FACTORS[self.factor][0](theta, B1) * self.polynomial(theta_o)

    def gradient(self, theta: float, B1: float, theta_o: float) -> tuple[float, float, float]:
        """Partial derivatives ``(dp/dtheta, dp/dB1, dp/dtheta_o)``.

        Parameters
        ----------
        theta, B1, theta_o : float
            Pitch attitude, cyclic and collective [unstated].

        Returns
        -------
        tuple of 3 float
            The three partial derivatives [unstated].
        """
        fac = FACTORS[self.factor][0](theta, B1)
        dth, db1 = FACTORS[self.factor][1](theta, B1)
        poly = self.polynomial(theta_o)
        return dth * poly, db1 * poly, fac * self.polynomial_derivative(theta_o)


@dataclass
class HoverCaseModel:
    """The case-study model of eq. (3.16) with its published equilibrium and linearization (eq. 3.19).

    Attributes
    ----------
    parameters : dict of Parameter
        The fifteen parameter polynomials (:data:`PARAMETERS`).
    w_c : float
        The constant w_c [unstated].

    x0, u0 : ndarray
        The text's equilibrium (after eq. 3.17) [unstated].
    A_printed, B_printed : ndarray
        The linearized matrices as printed in eq. (3.19) [unstated].
    sources : dict
        Citations (``model``, ``w_c``, ``equilibrium``, ``A``, ``B``, ``controllability_rank``,
        ``observability_rank``).
    published : dict
        Published values of the file (``w_c``, the claimed ranks) as :class:`analysis.io.Published`.
    meta : dict
        Notes of the data file (units, the C matrix, alternatives of garbled entries).
    file : Path
        The data file read.
    """

    parameters: dict
    w_c: float
    x0: np.ndarray
    u0: np.ndarray
    A_printed: np.ndarray
    B_printed: np.ndarray
    sources: dict = field(default_factory=dict)
    published: dict = field(default_factory=dict)
    meta: dict = field(default_factory=dict)
    file: Path | None = None

    states = STATES
    inputs = INPUTS
    outputs = OUTPUTS

    # --- the model --------------------------------------------------------------------------------------------
    def parameter_values(self, x, u) -> dict:
        """Every parameter (and ``-w_c``) at state ``x`` and input ``u``.

        Parameters
        ----------
        x : array_like, shape (6,)
            State :data:`STATES` [unstated].
        u : array_like, shape (2,)
            Input :data:`INPUTS` [unstated].

        Returns
        -------
        dict of str to float
            Each parameter's value by name, and ``"-w_c"`` [unstated].
        """
        x = np.asarray(x, dtype=float)
        u = np.asarray(u, dtype=float)
        th, b1, tho = x[_I_THETA], u[_I_B1], u[_I_THO]
        vals = {k: p.value(th, b1, tho) for k, p in self.parameters.items()}
        vals["-w_c"] = -self.w_c
        return vals

    def matrices(self, x, u) -> tuple[np.ndarray, np.ndarray]:
        """``A(x, u)`` and ``B(x, u)`` of eq. (3.16) (state-dependent, not the Jacobians).

        Parameters
        ----------
        x : array_like, shape (6,)
            State [unstated].
        u : array_like, shape (2,)
            Input [unstated].

        Returns
        -------
        A, B : ndarray
            Shapes (6, 6) and (6, 2) [unstated].
        """
        vals = self.parameter_values(x, u)
        A = np.zeros((6, 6))
        for ij in KINEMATIC:
            A[ij] = 1.0
        for ij, name in A_LAYOUT.items():
            A[ij] = vals[name]
        B = np.zeros((6, 2))
        for ij, name in B_LAYOUT.items():
            B[ij] = vals[name]
        return A, B

    def f(self, x, u) -> np.ndarray:
        """State derivative ``f(x, u) = A(x, u) x + B(x, u) u``, eq. (3.16).

        Parameters
        ----------
        x : array_like, shape (6,)
            State :data:`STATES` [unstated].
        u : array_like, shape (2,)
            Input :data:`INPUTS` [unstated].

        Returns
        -------
        ndarray, shape (6,)
            ``x'`` [unstated].

        Raises
        ------
        ValueError
            When ``x`` does not have 6 entries or ``u`` 2.
        """
        x = np.asarray(x, dtype=float)
        u = np.asarray(u, dtype=float)
        if x.shape != (6,) or u.shape != (2,):
            raise ValueError(f"x must have 6 entries {STATES} and u 2 entries {INPUTS}; got {x.shape}, {u.shape}")
        A, B = self.matrices(x, u)
        return A @ x + B @ u

    def f_xu(self, z) -> np.ndarray:
        """``f`` of the stacked vector ``z = [x, u]`` (8 entries).

        Parameters
        ----------
        z : array_like, shape (8,)
            State then input [unstated].

        Returns
        -------
        ndarray, shape (6,)
            ``x'`` [unstated].
        """
        z = np.asarray(z, dtype=float)
        return self.f(z[:6], z[6:])

    @property
    def C(self) -> np.ndarray:
        """Output matrix built from the text's definition ``y = [theta, x4]``: one unit row per output."""
        C = np.zeros((len(OUTPUTS), len(STATES)))
        for i, name in enumerate(OUTPUTS):
            C[i, STATES.index(name)] = 1.0
        return C

    def output(self, x) -> np.ndarray:
        """``y = C x``.

        Parameters
        ----------
        x : array_like, shape (6,)
            State [unstated].

        Returns
        -------
        ndarray, shape (2,)
            ``[theta, x4]`` [unstated].
        """
        return self.C @ np.asarray(x, dtype=float)

    def exact_jacobian(self, x, u) -> tuple[np.ndarray, np.ndarray]:
        """``df/dx`` and ``df/du`` by differentiating the polynomials analytically (product rule).

        ``df_i/dz = A_i(x, u) [z in x] + B_i(x, u) [z in u] + sum_k dA_ik/dz x_k + sum_k dB_ik/dz u_k``, where
        only theta, B1 and theta_o enter the parameters. At ``x = 0, u = 0`` the sums vanish and the Jacobians are
        ``A(0, 0)`` and ``B(0, 0)``. An independent reference for the perturbation Jacobian.

        Parameters
        ----------
        x : array_like, shape (6,)
            State [unstated].
        u : array_like, shape (2,)
            Input [unstated].

        Returns
        -------
        Jx, Ju : ndarray
            ``df/dx`` (6, 6) and ``df/du`` (6, 2) [unstated].
        """
        x = np.asarray(x, dtype=float)
        u = np.asarray(u, dtype=float)
        A, B = self.matrices(x, u)
        Jx, Ju = A.copy(), B.copy()
        th, b1, tho = x[_I_THETA], u[_I_B1], u[_I_THO]
        for layout, vec in ((A_LAYOUT, x), (B_LAYOUT, u)):
            for (i, k), name in layout.items():
                if name not in self.parameters:
                    continue  # the constant -w_c
                dth, db1, dtho = self.parameters[name].gradient(th, b1, tho)
                Jx[i, _I_THETA] += dth * vec[k]
                Ju[i, _I_B1] += db1 * vec[k]
                Ju[i, _I_THO] += dtho * vec[k]
        return Jx, Ju

    def with_coefficients(self, name: str, coefficients) -> "HoverCaseModel":
        """A copy with one parameter's coefficients replaced (to test a reading of a garbled entry).

        Parameters
        ----------
        name : str
            A parameter of :data:`PARAMETERS`.
        coefficients : sequence of 3 float
            ``(c2, c1, c0)`` [unstated].

        Returns
        -------
        HoverCaseModel
            The copy; the parameter's ``interpretation`` reads ``"alternative reading"``.

        Raises
        ------
        KeyError
            For an unknown parameter name.
        """
        p = self.parameters[name]
        params = dict(self.parameters)
        params[name] = Parameter(name, tuple(float(c) for c in coefficients), p.factor, p.source,
                                 "alternative reading")
        return HoverCaseModel(params, self.w_c, self.x0, self.u0, self.A_printed, self.B_printed, self.sources,
                              self.published, self.meta, self.file)


def load_hover_case(name: str = "hover_case_eq3_16") -> HoverCaseModel:
    """Read the case-study data file (parameter polynomials, w_c, equilibrium, printed eq. 3.19).

    Parameters
    ----------
    name : str
        Data-file name or path.

    Returns
    -------
    HoverCaseModel
        The model with its published equilibrium, printed linearization, sources and notes.

    Raises
    ------
    DataError
        On a missing parameter, an unknown factor, malformed coefficients or matrices.
    """
    data = load_toml(name)
    file = data["__file__"]
    ptab = data.get("parameters")
    if not isinstance(ptab, dict):
        raise DataError(f"{file}: table 'parameters' is missing")
    params = {}
    for pname in PARAMETERS:
        if pname not in ptab:
            raise DataError(f"{file}: field 'parameters.{pname}' is missing")
        p = ptab[pname]
        coeffs = p.get("coefficients")
        if (not isinstance(coeffs, list) or len(coeffs) != 3
                or not all(isinstance(c, (int, float)) and np.isfinite(c) for c in coeffs)):
            raise DataError(f"{file}: field 'parameters.{pname}.coefficients' must be 3 finite numbers [c2, c1, c0]")
        if p.get("factor") not in FACTORS:
            raise DataError(f"{file}: field 'parameters.{pname}.factor' must be one of {list(FACTORS)}, "
                            f"got {p.get('factor')!r}")
        if not isinstance(p.get("source"), str) or not p["source"].strip():
            raise DataError(f"{file}: field 'parameters.{pname}.source' is missing")
        params[pname] = Parameter(pname, tuple(float(c) for c in coeffs), p["factor"], p["source"],
                                  p.get("interpretation", ""))
    extra = set(ptab) - set(PARAMETERS)
    if extra:
        raise DataError(f"{file}: unknown parameters {sorted(extra)}")
    values = published_values(data, file)
    if "w_c" not in values:
        raise DataError(f"{file}: field 'values.w_c' is missing")
    eq = data.get("equilibrium", {})
    x0 = np.asarray(eq.get("x0", []), dtype=float)
    u0 = np.asarray(eq.get("u0", []), dtype=float)
    if x0.shape != (6,) or u0.shape != (2,):
        raise DataError(f"{file}: fields 'equilibrium.x0' and 'equilibrium.u0' must have 6 and 2 numbers")
    lin = data.get("linear", {})
    A_t, B_t = lin.get("A", {}), lin.get("B", {})
    A = matrix_field(A_t, file, "linear.A.", (6, 6))
    B = matrix_field(B_t, file, "linear.B.", (6, 2))
    sources = {"model": data.get("model", {}).get("source", data.get("source", "")),
               "parameters": params["x_u"].source,
               "w_c": values["w_c"].source, "equilibrium": eq.get("source", ""),
               "A": A_t.get("source", ""), "B": B_t.get("source", "")}
    for k in ("controllability_rank", "observability_rank"):
        if k in values:
            sources[k] = values[k].source
    meta = {k: v for k, v in data.items() if k not in ("parameters", "values", "equilibrium", "linear", "__file__")}
    meta["m_u"] = dict(ptab["m_u"])
    return HoverCaseModel(parameters=params, w_c=values["w_c"].value, x0=x0, u0=u0, A_printed=A, B_printed=B,
                          sources=sources, published=values, meta=meta, file=Path(file))

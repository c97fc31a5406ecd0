"""Large rotor-state models for the benchmarks, generated deterministically (no stored data).

A real rotorcraft model with inflow, flap, lag and engine states has 30 to 120 states: the rigid body and a few
slow rotor states, and many fast, stable, weakly coupled ones. :func:`rotor_state_model` builds one: the project's
X-Cell 60 linearization at 10 m/s with its rotor states kept (12 states: the rigid body, flapping ``a1, b1``,
rotor speed and governor; :func:`analysis.pipeline.proofmodels.xcell_models`) augmented with

* lag (lead-lag) pairs ``lagK, lagK_dot``: second-order modes in companion form, natural frequency 25-90 rad/s,
  damping ratio 0.05-0.3 (lightly damped, as a blade's lag mode is);
* inflow states ``infK``: first order, time constant 0.01-0.05 s (dynamic inflow, Pitt-Peters);

until the model has ``n`` states. Each added state is driven by two or three rigid-body states and drives two or
three rigid-body rows, with entries small against the rigid-body ones (weak coupling), and a few added states
couple among themselves. Entries are rounded to four significant figures and declared to ``atol`` 1e-6 like the
X-Cell's. Same ``n`` and ``seed``: the same model, bit for bit.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

__all__ = ["rotor_state_model", "BASE"]

#: The proof model the large models extend.
BASE = "xcell_10mps_12"

_BASES: dict = {}


def _base():
    if BASE not in _BASES:
        from analysis.pipeline.proofmodels import xcell_models

        _BASES[BASE] = xcell_models()[BASE]
    return _BASES[BASE]


def _r4(x: np.ndarray) -> np.ndarray:
    """Rounded to four significant figures (as printed)."""
    return np.array([float(f"{v:.4g}") for v in np.ravel(x)]).reshape(np.shape(x))


def rotor_state_model(n: int, seed: int = 0):
    """The X-Cell's 12-state model augmented with lag and inflow states up to ``n`` states.

    Parameters
    ----------
    n : int
        Number of states (at least 12).
    seed : int
        Seed of the generator (numpy's default_rng).

    Returns
    -------
    analysis.io.LinearModel
        SI units; the base model's trim, B, C and D kept (the added states have no control input and are not
        measured).
    """
    m0 = _base()
    n0 = m0.n_states
    if n < n0:
        raise ValueError(f"at least {n0} states")
    rng = np.random.default_rng(seed)
    rigid = [k for k, s in enumerate(m0.states) if s in ("u", "w", "q", "theta", "v", "p", "r", "phi")]
    names, units, blocks = [], [], []
    k = 0
    while len(names) < n - n0:
        k += 1
        if n - n0 - len(names) >= 2 and k % 3:
            wn, zeta = rng.uniform(25.0, 90.0), rng.uniform(0.05, 0.3)
            names += [f"lag{k}", f"lag{k}_dot"]
            units += ["rad", "rad/s"]
            blocks.append(np.array([[0.0, 1.0], [-wn * wn, -2.0 * zeta * wn]]))
        else:
            names.append(f"inf{k}")
            units.append("m/s")
            blocks.append(np.array([[-1.0 / rng.uniform(0.01, 0.05)]]))
    ne = len(names)
    A = np.zeros((n, n))
    A[:n0, :n0] = m0.A
    e0 = n0
    for b in blocks:
        s = b.shape[0]
        A[e0:e0 + s, e0:e0 + s] = b
        e0 += s
    scale_rows = np.maximum(np.abs(m0.A[rigid][:, rigid]).max(axis=1), 1.0)
    for j in range(ne):
        col = n0 + j
        # driven by two or three rigid-body states (into the last row of its block: the acceleration of a lag)
        for c in rng.choice(rigid, size=rng.integers(2, 4), replace=False):
            A[col, c] = rng.normal(0.0, 0.5)
        # drives two or three rigid-body rows, weakly: a fraction of a percent of the row's largest entry
        for i in rng.choice(len(rigid), size=rng.integers(2, 4), replace=False):
            A[rigid[i], col] = rng.normal(0.0, 2e-3) * scale_rows[i]
        # a few couplings among the added states
        if rng.uniform() < 0.3:
            other = n0 + int(rng.integers(ne))
            if other != col:
                A[col, other] = rng.normal(0.0, 0.2)
    A[n0:, :] = _r4(A[n0:, :])
    A[:n0, n0:] = _r4(A[:n0, n0:])
    B = np.vstack([m0.B, np.zeros((ne, m0.B.shape[1]))])
    C = np.hstack([m0.C, np.zeros((m0.C.shape[0], ne))]) if m0.C is not None else None
    return replace(m0, name=f"xcell_10mps_{n}", title=f"X-Cell 60 at 10 m/s with {ne} lag and inflow states added "
                   f"({n} states, generated)", A=A, B=B, C=C, states=list(m0.states) + names,
                   state_units=list(m0.state_units) + units, accuracy={}, meta=dict(m0.meta))

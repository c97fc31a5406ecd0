"""Damping, participation factors, mode naming and eigenvalue tracking on hand-checkable cases."""

import numpy as np
import pytest

from analysis.numerics.modes import damp, modal_analysis, participation_factors, track_eigenvalues


def companion(coeffs):
    """Companion matrix of the monic polynomial with the given coefficients (highest power first)."""
    c = np.asarray(coeffs, float)
    n = len(c) - 1
    A = np.zeros((n, n))
    A[0, :] = -c[1:]
    A[1:, :-1] = np.eye(n - 1)
    return A


def test_damp_matlab_example():
    """MATLAB `damp` documentation example: poles of s^3 + 2 s - 3.

    MathWorks, "damp: Natural frequency and damping ratio", example "Natural Frequency, Damping Ratio and Poles
    of Continuous-Time System": pole 1 with damping -1 and frequency 1; poles -0.5 +/- 1.6583i with damping 0.2887
    and frequency 1.7321 rad/s.
    """
    poles = np.linalg.eigvals(companion([1, 0, 2, -3]))
    wn, zeta = damp(poles)
    order = np.argsort(poles.imag)
    wn, zeta, poles = wn[order], zeta[order], poles[order]
    assert poles[1] == pytest.approx(1.0)
    assert zeta[1] == pytest.approx(-1.0) and wn[1] == pytest.approx(1.0)
    assert poles[2] == pytest.approx(-0.5 + 1.6583j, abs=1e-4)
    assert zeta[0] == pytest.approx(0.2887, abs=1e-4) and zeta[2] == pytest.approx(0.2887, abs=1e-4)
    assert wn[2] == pytest.approx(1.7321, abs=1e-4)


def test_damp_origin_is_undefined():
    wn, zeta = damp([0.0])
    assert wn[0] == 0 and np.isnan(zeta[0])


def test_participation_diagonal_and_unit_invariance():
    A = np.diag([-1.0, -2.0])
    _, _, P = participation_factors(A)
    assert np.allclose(P, np.eye(2))
    # rescaling a state (ft -> m) changes eigenvectors but not participation factors
    B = np.array([[-1.0, 0.5], [0.2, -3.0]])
    S = np.diag([0.3048, 1.0])
    _, _, P1 = participation_factors(B)
    _, _, P2 = participation_factors(S @ B @ np.linalg.inv(S))
    assert np.allclose(np.sort(P1, axis=None), np.sort(P2, axis=None))


def test_mode_quantities_second_order():
    # x'' + 2 zeta wn x' + wn^2 x = 0 with wn = 2 rad/s, zeta = 0.1
    wn, zeta = 2.0, 0.1
    A = np.array([[0.0, 1.0], [-wn**2, -2 * zeta * wn]])
    (m,) = modal_analysis(A, ["theta", "q"], {"osc": {"oscillatory": True, "states": ("theta", "q")}})
    assert m.name == "osc" and m.oscillatory
    assert m.wn == pytest.approx(wn) and m.zeta == pytest.approx(zeta)
    assert m.period == pytest.approx(2 * np.pi / (wn * np.sqrt(1 - zeta**2)))
    assert m.t_half_or_double == pytest.approx(np.log(2) / (zeta * wn))
    assert m.stable


def test_r50_modes_named_from_eigenvectors(r50_eq3_25):
    modes = modal_analysis(r50_eq3_25.A, r50_eq3_25.states)
    assert sorted(modes.names) == ["heave", "phugoid", "pitch"]
    assert modes["heave"].dominant(1) == ["w"]
    assert modes["heave"].time_constant == pytest.approx(-1 / r50_eq3_25.A[1, 1], rel=1e-3)
    assert modes["phugoid"].oscillatory and not modes["phugoid"].stable
    with pytest.raises(KeyError, match="no mode named"):
        modes["Dutch roll"]


def test_track_eigenvalues_does_not_resort():
    # two real roots crossing: sorting would swap them at the crossing, tracking must not
    mats = [np.diag([t, 1.0 - t]) for t in np.linspace(0, 1, 11)]
    tr = track_eigenvalues(mats)
    col = [np.argmin(np.abs(tr[0] - 0.0))][0]
    assert np.allclose(tr[:, col].real, np.linspace(0, 1, 11))


# ------------------------------------------------------------------------------------- degenerate dynamics
def test_defective_A_marks_its_modes_uncertain():
    """A Jordan block (heave and pitch coupled with equal roots): the eigenvectors are not independent."""
    from analysis.numerics.modes import DEFECTIVE_CONDITION, eigen_analysis

    A = np.array([[-0.5, 1.0, 0.0], [0.0, -0.5, 0.0], [0.0, 0.0, -2.0]])
    lam, V, P, cond = eigen_analysis(A)
    assert np.allclose(P.sum(axis=0), 1.0) and np.all(np.isfinite(P))
    mt = modal_analysis(A, ["w", "q", "u"])
    by_root = {round(m.eigenvalue.real, 3): m for m in mt}
    assert by_root[-0.5].uncertain and by_root[-0.5].condition >= DEFECTIVE_CONDITION
    assert not by_root[-2.0].uncertain and by_root[-2.0].condition < 10
    assert any("(uncertain: defective A)" in r[0] for r in mt.rows())
    assert mt.uncertain and all(m.uncertain for m in mt.uncertain)


def test_nilpotent_A_has_modes_and_no_singular_matrix_error():
    """Found by the fuzzer: an A with one gravity and one kinematic entry only is nilpotent (all roots 0)."""
    A = np.array([[0.0, 0.0, 0.0, -9.81], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
    mt = modal_analysis(A, ["u", "w", "q", "theta"])
    assert len(mt) == 4 and all(m.neutral and not m.stable for m in mt)
    assert all(m.stability == "neutrally stable" and np.isnan(m.t_half_or_double) for m in mt)


def test_purely_imaginary_pair_is_neutrally_stable():
    mt = modal_analysis(np.array([[0.0, 1.0], [-4.0, 0.0]]), ["u", "theta"])
    (m,) = list(mt)
    assert m.neutral and not m.stable and m.stability == "neutrally stable"
    assert np.isnan(m.t_half_or_double) and not np.isinf(m.t_half_or_double)
    assert abs(m.wn - 2.0) < 1e-12 and not m.uncertain
    assert "doubles" not in mt.rows()[0][7]


def test_slightly_unstable_pair_is_not_called_neutral():
    mt = modal_analysis(np.array([[1e-6, 1.0], [-4.0, 1e-6]]), ["u", "theta"])
    (m,) = list(mt)
    assert not m.neutral and not m.stable and m.stability == "unstable, doubles" and np.isfinite(m.t_half_or_double)

"""Optimisation: the unit-rms optima in closed form and the unit-peak K = 2 optimum with its
dual-LP certificate (tests/optimize/optimize_test.cpp, tests/optimize/certificate_test.cpp)."""
import numpy as np
import pytest

import quench

OPTIMUM_REL = 1e-10      # converged optimum vs closed form (feasibility_tol 1e-11)
COEFFICIENT_REL = 1e-7   # coefficients at a flat optimum are determined to ~sqrt(OPTIMUM_REL)
GAP_ABS = 1e-9           # dual-LP gap at a converged optimum


@pytest.mark.parametrize("K", [1, 3, 8])
def test_unit_rms_gmax_is_the_truncated_square_series(K):
    # maximise sum b_k/k on (1/2) sum b_k^2 = 1: Cauchy-Schwarz gives b_k = c/k, c = sqrt(2/S),
    # G_max = sqrt(2 S), S = sum 1/k^2 over k = 1, 3, ..., 2K-1 (the series is positive on (0, pi)).
    r = quench.optimize_waveform(quench.OptimizerOptions(harmonics=K, objective="gmax",
                                                         constraints=quench.WaveformConstraints(normalisation="unit_rms")))
    k = 2 * np.arange(K) + 1
    S = np.sum(1.0 / k**2)
    assert r.optimal, r.summary.brief_report()
    assert r.objective == pytest.approx(np.sqrt(2 * S), rel=OPTIMUM_REL)
    assert np.allclose(r.b, np.sqrt(2 / S) / k, rtol=COEFFICIENT_REL, atol=0)


def test_unit_peak_gmax_K2_and_its_certificate():
    # g = b1 sin t + b3 sin 3t = A s - B s^3 (s = sin t, A = b1 + 3 b3, B = 4 b3), G_max = A - 2B/3.
    # With max g = 1 at s*^2 = A/(3B): B = 4A^3/27, G_max = A - 8A^3/81, largest at A^2 = 81/24,
    # so G_max = 2A/3 = sqrt(3/2) (and g/s = A - B s^2 >= A/2 > 0: positivity holds).
    options = quench.OptimizerOptions(harmonics=2)  # gmax under unit peak: the C++ defaults
    assert options.objective == "gmax" and options.constraints.normalisation == "unit_peak"
    r = quench.optimize_waveform(options)
    assert r.optimal, r.summary.brief_report()
    assert r.optimal is True and "bound method" not in repr(r)  # every member is data
    assert r.summary.brief_report().startswith(r.summary.solver + ": converged — " + r.summary.message + "; ")
    assert r.objective == pytest.approx(np.sqrt(1.5), rel=OPTIMUM_REL)
    c = quench.certify(options, quench.ObjectiveContext(), r.b, r.objective)
    assert c.kind == "dual LP"
    assert c.termination == "bounded"
    assert isinstance(c.detail, quench.DualLpCertificate) and c.detail.points >= 1
    assert c.brief_report() == "certificate (dual LP): bounded — " + c.message
    assert c.bound >= r.objective - GAP_ABS
    assert c.gap <= GAP_ABS
    # the waveform the optimum describes meets the unit peak on a dense scan
    t = np.linspace(0.0, np.pi, 20001)
    assert quench.Waveform.fourier(r.b).g(t).max() <= 1 + 1e-9


def test_bad_options_raise_the_library_message():
    with pytest.raises(quench.InputError, match="harmonics"):
        quench.optimize_waveform(quench.OptimizerOptions(harmonics=0))
    with pytest.raises(TypeError, match="unknown field 'harmonix'"):
        quench.OptimizerOptions(harmonix=3)

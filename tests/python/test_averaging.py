"""Effective friction against closed forms and a numpy quadrature (tests/averaging/averaging_test.cpp)."""
import numpy as np
import pytest

import quench

CLOSED_FORM_REL = 1e-10  # the library's kernels vs its quadrature oracle (averaging.hpp)
BRUTE_FORCE_ABS = 2e-6   # midpoint rule on 2e6 nodes across one jump of height 2 mu_s: ~ mu_s/n

MU_S, MU_M, V_M = 0.4, 0.29, 0.2  # the paper's parameters (docs/model.md, section 1)


def test_decreasing_sine_outside_the_band_is_bessel_i0():
    # For v >= a_T G_max, u = v - a_T cos(tau) > 0, and (1/pi) int_0^pi exp(a cos tau) dtau = I0(a):
    #   mu_bar = mu_m + (mu_s - mu_m) exp(-v/v_m) I0(a_T/v_m),  mu_bar' = -(mu_s - mu_m)/v_m exp(..) I0(..)
    law = quench.DecreasingLaw(MU_S, MU_M, V_M)
    a_T = 0.5
    ef = quench.EffectiveFriction(law, quench.Waveform.sine(), a_T)
    v = np.array([0.5, 0.8, 1.0, 2.0, 3.0])
    e = (MU_S - MU_M) * np.exp(-v / V_M) * np.i0(a_T / V_M)
    assert np.allclose(ef.value(v), MU_M + e, rtol=CLOSED_FORM_REL, atol=0)
    assert np.allclose(ef.slope(v), -e / V_M, rtol=CLOSED_FORM_REL, atol=0)
    assert np.allclose(ef.value(-v), -ef.value(v), rtol=CLOSED_FORM_REL)  # odd in v


def test_stribeck_triangle_inside_the_band_by_brute_force():
    # mu_bar(v) = (1/pi) int_0^pi mu(v + a_T G(tau)) dtau (13), mu odd with mu_+ the Stribeck cubic
    # (3), G of the triangle from its closed form: the midpoint rule over a sign change of u.
    law = quench.StribeckLaw(MU_S, MU_M, V_M)
    a_T = 0.4
    n = 2_000_000
    tau = (np.arange(n) + 0.5) * np.pi / n
    H = np.where(tau <= np.pi / 2, tau**2 / np.pi, 2 * tau - tau**2 / np.pi - np.pi / 2)  # int_0^tau g
    G = H - np.pi / 4  # G_max = pi/4
    ef = quench.EffectiveFriction(law, quench.Waveform.triangle(), a_T)
    for v in (0.05, 0.15, 0.25):  # all inside |v| < a_T G_max = 0.314
        u = v + a_T * G
        w = np.abs(u) / V_M
        mu = np.sign(u) * (MU_S - 1.5 * (MU_S - MU_M) * (w - w**3 / 3))
        assert ef.value(v) == pytest.approx(mu.mean(), abs=BRUTE_FORCE_ABS)
        assert ef.evaluate(v).sign_change


def test_zero_dither_at_zero_speed_is_set_valued():
    law = quench.DecreasingLaw(MU_S, MU_M, V_M)
    ef = quench.EffectiveFriction(law, quench.Waveform.sine(), 0.0)
    assert ef.kernel_name() == "law"
    with pytest.raises(quench.InputError):
        ef.evaluate(0.0)

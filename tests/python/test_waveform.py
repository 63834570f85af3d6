"""Waveforms: moments against closed forms and numpy brute force, normalisation, the C++ errors
(the same facts as tests/model/waveform_test.cpp)."""
import numpy as np
import pytest

import quench

EXACT_REL = 1e-13        # closed forms evaluated in floating point (a few ulps)
BRUTE_FORCE_REL = 1e-9   # numpy trapezoid on 2e6 intervals of a piecewise-smooth integrand
INTERPOLANT_REL = 1e-12  # moments of the piecewise-linear interpolant, exact up to summation rounding


def brute_moments(g, n=2_000_000):
    """G_max and <G^2> by numpy alone: G = cumulative integral of g minus its mean over [0, pi]
    (G is even and pi-antiperiodic in |G|, so half a period gives the period's moments)."""
    t = np.linspace(0.0, np.pi, n + 1)
    y = g(t)
    H = np.concatenate(([0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(t))))
    G = H - H[-1] / 2  # (6): G = H - G_max, G_max = H(pi)/2 (38)
    return H[-1] / 2, np.trapz(G * G, t) / np.pi


def triangle(t):  # (7)-(9) on [0, pi]
    return np.where(t <= np.pi / 2, 2 * t / np.pi, 2 - 2 * t / np.pi)


@pytest.mark.parametrize(
    "make, G_max, mean_G2",
    [
        # sine: G = -cos t; square: G = t - pi/2 on (0, pi); triangle: H(pi) = pi/2.
        (quench.Waveform.sine, 1.0, 0.5),
        (quench.Waveform.square, np.pi / 2, np.pi**2 / 12),
        (quench.Waveform.triangle, np.pi / 4, None),
    ],
)
def test_closed_form_moments(make, G_max, mean_G2):
    w = make()
    assert w.G_max() == pytest.approx(G_max, rel=EXACT_REL)
    if mean_G2 is not None:
        assert w.mean_G2() == pytest.approx(mean_G2, rel=EXACT_REL)
    assert w.peak() == pytest.approx(1.0, rel=EXACT_REL)


def test_triangle_moments_by_brute_force():
    G_max, mean_G2 = brute_moments(triangle)
    w = quench.Waveform.triangle()
    assert w.G_max() == pytest.approx(G_max, rel=BRUTE_FORCE_REL)
    assert w.mean_G2() == pytest.approx(mean_G2, rel=BRUTE_FORCE_REL)
    t = np.linspace(0.0, np.pi, 1001)
    assert np.allclose(w.g(t), triangle(t), rtol=EXACT_REL, atol=EXACT_REL)


def test_fourier_unit_rms_is_half_sum_of_squares():
    # (40): (1/2pi) int g^2 = (1/2) sum b_k^2 for an odd-harmonic sine series (Parseval).
    b = np.array([1.0, 0.3, -0.05])
    w = quench.Waveform.fourier(b).normalised("unit_rms")
    c = w.sine_coefficients()
    assert 0.5 * np.sum(c**2) == pytest.approx(1.0, rel=EXACT_REL)
    assert w.rms() == pytest.approx(1.0, rel=EXACT_REL)
    # G_max = sum b_k/k (38), ties the coefficients to the moments.
    k = 2 * np.arange(len(c)) + 1
    assert w.G_max() == pytest.approx(np.sum(c / k), rel=EXACT_REL)


def test_sampled_sine_is_its_linear_interpolant():
    # H(pi) of the interpolant of sin on nodes i h, h = pi/(n-1), is the trapezoid sum
    # h sum_i sin(i h) = h cot(h/2), so G_max = (h/2) cot(h/2) = 1 - h^2/12 + O(h^4).
    t = np.linspace(0.0, np.pi, 257)
    h = t[1]
    w = quench.Waveform.sampled(np.sin(t))
    assert w.kind() == "sampled"
    assert w.G_max() == pytest.approx(h / 2 / np.tan(h / 2), rel=INTERPOLANT_REL)
    assert w.samples().shape == (257,)


def test_bad_input_raises_the_library_message():
    # messages of src/model/waveform_shapes.cpp and src/model/friction.cpp, with the key in front (error.hpp)
    with pytest.raises(quench.InputError, match="^b: a Fourier waveform needs at least one coefficient$") as e:
        quench.Waveform.fourier([])
    assert e.value.key == "b"
    assert isinstance(e.value, ValueError)
    with pytest.raises(ValueError, match=r"^mu_m: must not exceed mu_s \(the law must not rise from its static level\)$"):
        quench.StribeckLaw(0.2, 0.3, 0.2)
    with pytest.raises(quench.InputError, match=r"^unknown value 'unit_pk' \(valid: as_given, unit_peak, unit_rms\)$"):
        quench.Waveform.sine().normalised("unit_pk")


def test_a_waveform_that_breaks_assumption_5_is_refused_as_in_a_scene():
    # g = -sin t is negative on (0, pi): before, Python accepted it and unstable_a_T gave [0.447, 2.0]
    # where the sine gives [0.447, 1.0], while a scene refused the same coefficients.
    with pytest.raises(quench.InputError, match=r"^b: assumption 5 \(g > 0 on \(0, pi\)\) fails") as e:
        quench.Waveform.fourier([-1.0])
    assert e.value.key == "b"
    t = np.linspace(0.0, np.pi, 65)
    with pytest.raises(quench.InputError, match=r"^half_period_samples: assumption 5"):
        quench.Waveform.sampled(-np.sin(t))
    tt = 2 * np.pi * np.arange(64) / 64
    with pytest.raises(quench.InputError, match=r"^period_samples: assumption 5"):
        quench.Waveform.sampled_period(-np.sin(tt), False)
    # the explicit opt-out builds it, for a study of what the assumption rules out
    w = quench.Waveform.fourier([-1.0], check_assumptions=False)
    assert w.G_max() == pytest.approx(-1.0)
    assert quench.Waveform.fourier([1.0, 0.1]).G_max() > 0.0  # a valid waveform passes untouched

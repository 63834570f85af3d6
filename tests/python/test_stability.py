"""Stability of steady sliding: thresholds against closed forms (tests/averaging/stability_test.cpp,
tests/averaging/thresholds_test.cpp) and the Fig. 9a interval's exact end."""
import math

import numpy as np
import pytest

import quench

BOUNDARY_REL = 1e-9  # boundaries located by Brent (x tolerance 1e-13 relative) vs closed forms

MU_S, MU_M, V_M = 0.4, 0.29, 0.2
SYSTEM = quench.SystemParams(zeta=0.005, F=1.0)


def test_undithered_decreasing_boundary_v2D():
    # D(v0, 0) = 2 zeta + F mu'(v0) = 2 zeta - F (mu_s - mu_m)/v_m exp(-v0/v_m) = 0  (45)
    #   => v_2^D = v_m ln(F (mu_s - mu_m) / (2 zeta v_m))
    law = quench.DecreasingLaw(MU_S, MU_M, V_M)
    expected = V_M * np.log(SYSTEM.F * (MU_S - MU_M) / (2 * SYSTEM.zeta * V_M))
    assert quench.decreasing_v2(law, SYSTEM) == pytest.approx(expected, rel=BOUNDARY_REL)
    problem = quench.StabilityProblem(law, quench.Waveform.sine(), SYSTEM)
    t = quench.numerical_thresholds(problem, 0.0, 3.0, 2.0)
    assert t.v_upper_undithered == pytest.approx(expected, rel=BOUNDARY_REL)
    # the sign of D either side of it
    assert problem.damping(0.0, 0.9 * expected) < 0 < problem.damping(0.0, 1.1 * expected)


def test_undithered_stribeck_boundary_v2S():
    # D(v0, 0) = 2 zeta + F (a1 + 3 a3 v0^2) = 0 with a1, a3 of (22)  =>  v_2^S (36)
    law = quench.StribeckLaw(MU_S, MU_M, V_M)
    a1 = -1.5 * (MU_S - MU_M) / V_M
    a3 = 0.5 * (MU_S - MU_M) / V_M**3
    expected = np.sqrt((-2 * SYSTEM.zeta / SYSTEM.F - a1) / (3 * a3))
    th = quench.stribeck_thresholds(law, quench.Waveform.square(), SYSTEM)
    assert th.v2 == pytest.approx(expected, rel=BOUNDARY_REL)


def test_condition_32_holds_for_the_square_and_fails_for_a_narrow_peak():
    # Square: least D below a_T G_max is at v0 = 0 and a_T^3 = mu_s/(3 pi a3 <G^2>), 1.135887 by
    # hand (tests/averaging/stribeck_band_test.cpp); sin^81 t at unit rms fails, -0.119448 at a_T = 0.1.
    law = quench.StribeckLaw(MU_S, MU_M, V_M)
    sq = quench.stribeck_condition_32(law, quench.Waveform.square(), SYSTEM, 0.0, float("inf"))
    assert sq.holds() and sq.min_D == pytest.approx(1.135887, abs=1e-6)
    assert quench.stribeck_thresholds(law, quench.Waveform.square(), SYSTEM).condition_32.holds()
    p = 81
    b = [0.0] * ((p + 1) // 2)
    for k in range((p + 1) // 2):
        b[(p - 2 * k - 1) // 2] = 2.0 ** (1 - p) * (-1) ** ((p - 1) // 2 - k) * math.comb(p, k)
    spike = quench.Waveform.fourier(b).normalised("unit_rms")
    c = quench.stribeck_condition_32(law, spike, SYSTEM, 0.1, 0.1)
    assert not c.holds() and c.min_D == pytest.approx(-0.119448, abs=1e-6) and c.v == 0.0


def test_fig9a_triangle_interval_ends_on_the_lower_boundary():
    # The region lies between v0 = a_T G_max and the upper boundary (41); at v0 = 1 the triangle's
    # unstable a_T interval ends where v0 = a_T G_max, a_T = 1/(pi/4) = 4/pi.
    law = quench.make_friction_law("decreasing", mu_s=MU_S, mu_m=MU_M, v_m=V_M)
    problem = quench.StabilityProblem(law, quench.Waveform.triangle(), SYSTEM)
    (interval,) = problem.unstable_a_T(1.0, 0.0, 2.0)
    assert interval.hi == pytest.approx(4 / np.pi, rel=BOUNDARY_REL)
    # its lower end is on (41): decreasing_upper_boundary(a_T) = v0 there
    v_up = quench.decreasing_upper_boundary(law, quench.Waveform.triangle(), SYSTEM, interval.lo)
    assert v_up == pytest.approx(1.0, rel=BOUNDARY_REL)


def test_map_is_D_on_the_cell_centres():
    law = quench.DecreasingLaw(MU_S, MU_M, V_M)
    problem = quench.StabilityProblem(law, quench.Waveform.sine(), SYSTEM)
    m = problem.map(quench.Window(0.0, 1.5, 0.0, 3.0), 6, 5)
    assert m.D.shape == (6, 5)
    assert np.allclose(m.a_T, (np.arange(6) + 0.5) * 1.5 / 6)
    D = problem.damping(m.a_T[:, None], m.v0[None, :])  # broadcasting, as numpy does
    assert np.array_equal(D, m.D)
    assert m.unstable_fraction == pytest.approx(np.mean(m.D < 0))


def test_wrong_types_raise_type_error_and_bad_values_input_error():
    # Before: a str parameter gave a bare RuntimeError, hi = inf was accepted and t_end = nan was
    # "before the initial time".
    with pytest.raises(TypeError, match="keyword 'mu_s' must be a number, got str"):
        quench.make_friction_law("stribeck", mu_s="a")
    with pytest.raises(TypeError):
        quench.make_friction_law("stribeck", mu_s=True)
    law = quench.make_friction_law("stribeck", mu_s=0.4)
    problem = quench.StabilityProblem(law, quench.Waveform.sine(), quench.SystemParams())
    with pytest.raises(quench.InputError, match=r"^a_T_range\[1\]: ") as e:
        problem.unstable_a_T(0.1, 0.0, float("inf"))
    assert e.value.key == "a_T_range[1]"
    with pytest.raises(quench.InputError, match=r"^v0_range\[1\]: "):
        problem.unstable_v0(0.05, 0.0, float("nan"))

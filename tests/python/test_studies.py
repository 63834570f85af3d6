"""The studies layer's convergence study (run_convergence, a scene's [verify]) through Python: the
same checks as tests/app/verify_scene_test.cpp's convergence case, as mathematical facts."""
import numpy as np
import pytest

import quench

# Averaging is the R_T -> infinity limit of the full equation with an O(1/R_T^2) error in the
# boundary (model.md, "Averaging"): the fitted order of |error| in R_T is about -2. The C++ test
# accepts 0.25 around it for the same two-point fit.
ORDER_ABS = 0.25
BOUNDARY_REL = 1e-9  # StabilityProblem's boundaries vs the study's own averaging intervals


def test_simulated_boundary_converges_to_averaging_like_one_over_R_T_squared():
    law = quench.make_friction_law("decreasing", mu_s=0.4, mu_m=0.29, v_m=0.2)
    system = quench.SystemParams(zeta=0.005, F=1.0)
    sine = quench.Waveform.sine()
    growth = quench.GrowthRateOptions(duration=80.0)
    spec = quench.ConvergenceSpec(v0=[1.0], R_T=[20.0, 10.0], a_T_range=[0.3, 0.6], scan_points=4,
                                  a_T_tol=1e-4, growth=growth)
    out = quench.run_convergence(law, [("sine", sine)], system, spec)
    assert [p.R_T for p in out.points] == [20.0, 10.0]  # spec order
    # the study's averaging intervals are StabilityProblem's own
    expected = quench.StabilityProblem(law, sine, system).unstable_a_T(1.0, 0.3, 0.6)
    for p in out.points:
        assert len(p.averaging) == len(expected) == 1
        assert p.averaging[0][0] == pytest.approx(expected[0].lo, rel=BOUNDARY_REL)
        assert len(p.simulated) == 1 and p.match == [0]
    # one boundary inside the range (the upper end is the range edge), followed over R_T
    assert len(out.ends) == 1
    end = out.ends[0]
    assert not end.upper
    assert list(end.R_T) == [10.0, 20.0]  # ascending
    assert np.all(np.abs(end.error) > end.uncertainty)  # resolved by the growth-rate fit
    assert abs(end.error[1]) < abs(end.error[0]) / 3  # doubling R_T: about 4x smaller
    assert end.order == pytest.approx(-2.0, abs=ORDER_ABS)


def test_bad_convergence_options_raise_with_the_field():
    law = quench.make_friction_law("decreasing")
    with pytest.raises(quench.InputError) as e:
        quench.run_convergence(law, [("sine", quench.Waveform.sine())], quench.SystemParams(),
                               quench.ConvergenceSpec(v0=[1.0], R_T=[0.0]))
    assert "R_T" in str(e.value)

"""Stability by simulation from Python: the simulated unstable a_T set against the C++ result of
the same scene ([verify], which bisects it with the same growth-rate runs), and a simulated map
whose cells are those growth rates beside averaging's -D/2."""
import numpy as np
import pytest

import quench
from scene_reference import LAW, SYSTEM, scene_outputs

V0, R_T, DURATION = 0.3, 10.0, 20.0


def map_options():
    spec = quench.ConvergenceSpec()
    spec.growth.duration = DURATION  # the scene's duration; the rest at the [verify] defaults
    return spec, quench.SimulatedMapOptions(R_T=R_T, growth=spec.growth)


def test_simulated_unstable_set_matches_the_scene():
    outputs, _ = scene_outputs("verify", {"verify": {"v0": V0, "R_T": [R_T], "scan_points": 3, "a_T_tol": 1e-3,
                                                     "duration": DURATION}})
    point = outputs["verify"]["points"][0]
    spec, options = map_options()
    got = quench.simulated_unstable_a_T(LAW, quench.Waveform.sine(), SYSTEM, V0, *spec.a_T_range, options,
                                        scan_points=3, a_tol=1e-3)
    assert [[i.lo, i.hi] for i in got] == point["simulated_unstable_a_T"]
    # averaging's set [0, v0/G_max] = [0, 0.3]: at R_T = 10 simulation ends 1.5 % lower (O(1/R_T^2))
    assert point["averaging_unstable_a_T"] == [[0.0, pytest.approx(V0, rel=1e-9)]]
    assert got[-1].hi == pytest.approx(V0, rel=0.03)


def test_simulated_map_cells_are_growth_rates_beside_averaging():
    _, options = map_options()
    window = quench.Window(a_lo=0.1, a_hi=0.5, v_lo=0.25, v_hi=0.35)
    sm = quench.simulated_stability_map(LAW, quench.Waveform.sine(), SYSTEM, window, 4, 1, options)
    assert sm.rate.shape == sm.averaging_rate.shape == sm.valid.shape == (4, 1)
    np.testing.assert_allclose(sm.a_T, [0.15, 0.25, 0.35, 0.45])
    assert sm.v0[0] == pytest.approx(V0)
    problem = quench.StabilityProblem(LAW, quench.Waveform.sine(), SYSTEM)
    for i, a in enumerate(sm.a_T):
        cell = quench.simulated_growth_rate(LAW, quench.Waveform.sine(), SYSTEM, a, V0, options)
        assert sm.valid[i, 0] and cell.fitted()
        assert sm.rate[i, 0] == cell.rate  # the same run, bit for bit
        assert sm.averaging_rate[i, 0] == pytest.approx(-problem.damping(a, V0) / 2, rel=1e-12)
    # unstable below a_T = 0.3 and stable above, by both methods
    assert list(sm.rate[:, 0] > 0) == [True, True, False, False] == list(sm.averaging_rate[:, 0] > 0)
    assert sm.agreement == 1.0

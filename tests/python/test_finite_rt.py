"""The finite-R_T optimiser and its Floquet pictures from Python, against the C++ result of the
same scene ([finite_rt]) and against floquet_stability on both sides of a bisected edge."""
import numpy as np
import pytest

import quench
from scene_reference import LAW, SYSTEM, scene_outputs

SAME = 1e-12  # the same computation; result.json prints 17 significant digits


def design_options(**fields):
    o = quench.FiniteRtDesignOptions(**{"law": LAW, "a_T_max": 1.6, "random_starts": 0, **fields})
    o.evaluator.system = SYSTEM
    o.evaluator.belt_speeds = [1.0]
    return o


def test_design_at_finite_rt_matches_the_scene():
    outputs, _ = scene_outputs("finite_rt", {"finite_rt": {"R_T": [10], "harmonics": [2], "belt_speeds": [1.0],
                                                           "a_T_max": 1.6, "random_starts": 0, "waveforms": False}})
    expected = outputs["finite_rt"]["designs"][0]
    d = quench.design_at_finite_rt(design_options(), 10.0, 2)
    assert d.optimal is expected["optimal"] is True
    assert d.optimum.objective == pytest.approx(expected["objective"], rel=SAME)
    np.testing.assert_allclose(d.optimum.b, expected["b"], rtol=SAME)
    assert d.starts == expected["evidence"]["starts"] == 3  # averaging's optimum, the sine, the square series
    names = [c.name for c in d.candidates]
    assert names == [c["name"] for c in expected["candidates"]]
    for got, want in zip(d.candidates, expected["candidates"]):
        assert got.objective == pytest.approx(want["objective"], rel=SAME)
        assert got.averaging_objective == pytest.approx(want["averaging_objective"], rel=SAME)
        assert got.orbits_unfound == want["orbits_unfound"] == 0  # every orbit of these pictures found
    # the square's averaging value 2/pi (1/G_max at v0 = 1), and finite R_T needs less
    square = d.candidates[names.index("square")]
    assert square.averaging_objective == pytest.approx(2 / np.pi, rel=1e-9)
    assert square.objective < square.averaging_objective
    assert d.work.evaluations > 0 and d.work.orbit_solves > 0
    # the stated accuracy: the scene's, and the optimum's value re-located with an edge_tol 1000x
    # tighter lies within it (the edge tolerance edge_tol/R_T = 1e-8 in a_T)
    assert expected["accuracy"] == {"edge": pytest.approx(d.accuracy.edge, rel=SAME),
                                    "grid_spacing": pytest.approx(d.accuracy.grid_spacing, rel=SAME),
                                    "integrator_rel_tol": d.accuracy.integrator_rel_tol}
    assert d.accuracy.edge == pytest.approx(1e-7 / 10.0) and d.accuracy.grid_spacing == pytest.approx(16.0 / 24 / 10.0)
    tight = quench.FiniteRtContext(law=LAW, system=SYSTEM, R_T=10.0, belt_speeds=[1.0], D_T_max=16.0, edge_tol=1e-10)
    again = quench.finite_rt_picture(quench.Waveform.fourier(list(d.optimum.b)), 1.0, tight).required_D_T / 10.0
    assert abs(again - d.optimum.objective) <= d.accuracy.edge


def test_a_picture_edge_separates_a_stable_from_an_unstable_orbit():
    # the triangle at v0 = 1, R_T = 10 on the Fig. 11 system: unstable for D_T in [5.488, 12.60]
    # (results/fig11_decreasing_triangle, the [simulate.floquet] bisection of the same waveform)
    c = quench.FiniteRtContext(law=LAW, system=SYSTEM, R_T=10.0, belt_speeds=[1.0], D_T_max=16.0)
    p = quench.finite_rt_picture(quench.Waveform.triangle(), 1.0, c)
    assert p.unfound == 0 and p.stable_at_top
    assert len(p.unstable_D_T) == 1
    lo, hi = p.unstable_D_T[0]
    assert lo == pytest.approx(5.48801, abs=1e-4) and hi == pytest.approx(12.6018, abs=1e-3)
    # the lower edge: max|lambda| crosses 1, bisected to edge_tol; the upper: the sliding orbit
    # grazes (its least slip velocity reaches 0) and the sticking orbit beyond it is stable
    first, top = p.edges[0], p.edges[-1]
    assert first.kind == "stability" and first.stable_below and first.bracket <= c.edge_tol
    assert top.kind == "grazing" and not top.stable_below and top.D_T == pytest.approx(hi)
    for D, stable in [(hi - 1e-4, False), (hi + 1e-4, True)]:
        model = quench.SimulationModel(law=LAW, zeta=SYSTEM.zeta, F=SYSTEM.F, v0=1.0,
                                       tangential=quench.TangentialDither(quench.Waveform.triangle(), D, 10.0))
        slow = SYSTEM.F * quench.EffectiveFriction(LAW, quench.Waveform.triangle(), D / 10.0).value(1.0)
        f = quench.floquet_stability(model, slow, c.floquet)
        assert f.converged() and f.stable is stable


def test_bad_input_and_designs_that_cannot_be_stable_say_so():
    with pytest.raises(quench.InputError) as e:
        quench.design_at_finite_rt(design_options(), -1.0, 2)
    assert "R_T" in str(e.value)
    with pytest.raises(quench.InputError) as e:
        quench.design_at_finite_rt(design_options(objective="gmax"), 10.0, 2)
    assert e.value.key == "objective"
    # a_T_max = 0.8 lies inside every unit-peak K = 2 design's unstable set at v0 = 1
    d = quench.design_at_finite_rt(design_options(a_T_max=0.8), 10.0, 2)
    assert not d.optimal and d.optimum.summary.termination == "infeasible"
    assert "D_T_max" in d.optimum.summary.message


def test_a_signal_ends_a_long_design():
    # K = 8 with eight random starts at R_T = 3 takes minutes; the optimiser's checks between
    # evaluations see the handler's exception
    from alarm import ends_on_signal
    ends_on_signal(lambda: quench.design_at_finite_rt(design_options(random_starts=8), 3.0, 8))

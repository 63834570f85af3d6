"""Pareto fronts, robust designs and certify(result) from Python, each against the C++ result of
the same scene ([pareto], [optimize.robust], [optimize]): the bindings must return the numbers the
program computes, to the digits result.json keeps."""
import numpy as np
import pytest

import quench
from scene_reference import LAW, scene_outputs

SAME = 1e-12  # the same computation; result.json and the CSVs print 16-17 significant digits


def test_pareto_front_matches_the_scene():
    outputs, tables = scene_outputs("pareto", {"pareto": {"harmonics": 2, "points": 5, "starts": 2, "optima": False}})
    front = quench.pareto_front(2, quench.ParetoOptions(points=5, starts=2))
    assert front.method == outputs["pareto"]["fronts"][0]["method"] == "epsilon_constraint"
    assert front.not_converged == 0 and front.gaps == outputs["pareto"]["fronts"][0]["gaps"]
    np.testing.assert_allclose(front.G_max, tables["pareto"]["G_max"], rtol=SAME)
    np.testing.assert_allclose(front.mean_G2, tables["pareto"]["mean_G2"], rtol=SAME)
    assert all(p.termination == "converged" for p in front.points)
    # ascending G_max; its G_max end is the unit-peak K = 2 optimum sqrt(3/2) (b = (1.1482, 0.2296))
    assert np.all(np.diff(front.G_max) > 0)
    assert front.G_max[-1] == pytest.approx(np.sqrt(1.5), rel=1e-9)
    with pytest.raises(quench.InputError) as e:
        quench.pareto_front(2, quench.ParetoOptions(points=2))
    assert "points" in str(e.value)


def test_robust_design_matches_the_scene():
    outputs, _ = scene_outputs("robust", {"optimize": {
        "objective": "required_strength", "harmonics": [2], "normalisation": "unit_rms", "belt_speeds": [0.02, 0.08, 0.17],
        "evidence_starts": 0, "robust": {"laws": ["stribeck", "decreasing"], "v_m": [0.15, 0.25]}}})
    row = outputs["optimize"]["robust"]["rows"][0]
    options = quench.OptimizerOptions(harmonics=2, objective="required_strength",
                                      constraints=quench.WaveformConstraints(normalisation="unit_rms"))
    nominal = quench.ObjectiveContext(law=LAW, belt_speeds=[0.02, 0.08, 0.17])
    scenarios = [quench.Scenario(law=s["law"], parameters=s["parameters"], zeta=s["zeta"])
                 for s in outputs["optimize"]["robust"]["scenarios"]]
    r = quench.optimize_robust(options, nominal, quench.RobustOptions(scenarios=scenarios))
    assert r.result.optimal and row["termination"] == "converged"
    assert r.result.objective == pytest.approx(row["worst_case"], rel=SAME)
    np.testing.assert_allclose(r.scenario_values, row["scenario_values"], rtol=SAME)
    np.testing.assert_allclose(r.result.b, row["b"], rtol=SAME)
    assert r.worst == row["worst_scenario"] and r.stages_run == row["stages_run"]
    # the worst case is the largest scenario value (the smooth maximum is only how it is reached)
    assert r.result.objective == pytest.approx(max(r.scenario_values), rel=1e-15)


def test_certify_takes_the_result_alone_and_matches_the_scene():
    outputs, _ = scene_outputs("cert", {"optimize": {"objective": "gmax", "harmonics": [4], "compare_solver": False}})
    expected = outputs["optimize"]["runs"][0]["result"]
    r = quench.optimize_waveform(quench.OptimizerOptions(harmonics=4, objective="gmax"))
    assert isinstance(r, quench.OptimizationResult) and r.optimal is True
    assert "optimal=True" in repr(r) and "bound method" not in repr(r)
    c = quench.certify(r)
    assert c.kind == expected["certificate"] == "dual LP" and c.termination == "bounded"
    assert c.bound == pytest.approx(expected["bound"], rel=SAME)
    assert c.gap <= 1e-9 * c.bound
    # the same as the long form, which needs the problem again
    long_form = quench.certify(r.options, r.context, r.b, r.objective)
    assert long_form.bound == c.bound


def test_certify_keeps_the_law_of_its_context_alive():
    # the context (and its law) is held by the result: certify works after the caller dropped both
    r = quench.optimize_waveform(quench.OptimizerOptions(harmonics=2, objective="required_strength"),
                                 quench.ObjectiveContext(law=quench.DecreasingLaw(0.4, 0.29, 0.2), belt_speeds=[1.0]))
    import gc
    gc.collect()
    c = quench.certify(r, quench.CertificateOptions(evidence_starts=2))
    assert c.kind == "local" and c.termination == "evidence"
    assert r.context.law.name() == "decreasing"

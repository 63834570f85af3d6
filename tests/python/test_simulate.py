"""Simulation and verification: energy balance, the stick condition at every unstick, long-run
states on either side of v_2^S, Floquet's Liouville identity (tests/simulate/simulate_test.cpp,
tests/simulate/long_run_test.cpp, tests/simulate/floquet_test.cpp)."""
import numpy as np
import pytest

import quench

ENERGY_REL = 1e-8      # balance residual vs the energy scale at rel_tol 1e-10 (simulate_test.cpp)
STICK_REL = 1e-12      # unstick located by Brent on the explicit f_req(t) (event_tol 1e-14)
LIOUVILLE_REL = 1e-9   # det M vs exp(int tr J) at the map's rel_tol 1e-10

MU_S, MU_M, V_M = 0.4, 0.29, 0.2
STRIBECK = quench.StribeckLaw(MU_S, MU_M, V_M)
DECREASING = quench.DecreasingLaw(MU_S, MU_M, V_M)


@pytest.mark.parametrize("shape", ["sine", "triangle", "square"])
def test_energy_balance_closes(shape):
    # dE/dt = x' (x'' + x) = work rates of damping, friction and dither, for E = (x'^2 + x^2)/2
    model = quench.SimulationModel(law=STRIBECK, v0=0.05)
    model.tangential = quench.TangentialDither(getattr(quench.Waveform, shape)(), 0.4, 10.0)
    s = quench.simulate(model, quench.SimState(), 100.0, quench.IntegratorOptions(energy_balance=True))
    assert s.termination == "completed", s.message
    assert s.brief_report().startswith("simulation: completed — reached t = 100; ")
    assert abs(s.energy.residual()) <= ENERGY_REL * s.energy.scale()


def test_a_run_out_of_steps_says_so():
    # 50 steps cannot cover t = 100 at R_T = 10: the run ends at max_steps and says where
    model = quench.SimulationModel(law=STRIBECK, v0=0.05)
    model.tangential = quench.TangentialDither(quench.Waveform.sine(), 0.4, 10.0)
    s = quench.simulate(model, quench.SimState(), 100.0, quench.IntegratorOptions(max_steps=50))
    assert s.termination == "max_steps"
    assert s.message.startswith("max_steps reached at t = ")
    assert s.brief_report().startswith("simulation: max_steps — max_steps reached at t = ")
    r = quench.classify_long_run(model, quench.SimState(), 100.0, quench.LongRunOptions(),
                                 quench.IntegratorOptions(max_steps=50))
    assert (r.state, r.termination, r.run_termination) == ("undecided", "run_stopped", "max_steps")
    assert r.brief_report().startswith("long run: run_stopped — undecided: the run stopped at t = ")


def test_every_unstick_is_at_the_static_level():
    # Without dither a stick ends when the spring and damper force f_req = 2 zeta v0 + x reaches
    # the static friction mu_s F (simulate.hpp).
    model = quench.SimulationModel(law=STRIBECK, v0=0.05)
    events, series = quench.EventRecorder(), quench.TimeSeriesObserver(0.25)
    s = quench.simulate(model, quench.SimState(), 60.0, quench.IntegratorOptions(), [events, series])
    unsticks = [e for e in events.events if e.kind == "unstick" and e.t > 0]
    assert len(unsticks) >= 3 and s.unstick_events >= len(unsticks)
    for e in unsticks:
        assert 2 * model.zeta * model.v0 + e.x == pytest.approx(MU_S * model.F, rel=STICK_REL)
    samples = series.samples()
    assert samples.shape[1] == 3 and np.all(np.diff(samples[:, 0]) > 0)


def test_long_run_states_either_side_of_v2S():
    # v_2^S = 0.1988 (36): below it undithered sliding is unstable (D < 0) and the motion from rest
    # becomes the stick-slip cycle; above it (D > 0) a small offset decays to steady sliding.
    slow = quench.SimulationModel(law=STRIBECK, v0=0.05)
    r = quench.classify_long_run(slow, quench.SimState(), 600.0)
    assert r.state == "stick_slip_oscillation", r.message
    assert quench.oscillating(r.state)
    fast = quench.SimulationModel(law=STRIBECK, v0=0.25)
    start = quench.SimState(x=fast.F * STRIBECK.mu_plus(0.25) + 0.01, y=0.0, phase="slip_positive")
    r = quench.classify_long_run(fast, start, 400.0)
    assert r.state == "steady_sliding", r.message
    assert r.termination == "decided" and r.run_termination == "completed"
    assert r.brief_report() == "long run: decided — steady_sliding: " + r.message
    assert r.tail_sticks == 0


def test_floquet_det_is_liouville_and_stable_where_D_is_positive():
    # Fig. 11 system at a_T = 0.3, v0 = 1 (sine, R_T = 20, D_T = a_T R_T): a sliding orbit, for
    # which det M = exp(int tr J dt) (Liouville); averaging says D > 0 there, so it is stable.
    a_T, R = 0.3, 20.0
    model = quench.SimulationModel(law=DECREASING, v0=1.0)
    model.tangential = quench.TangentialDither(quench.Waveform.sine(), a_T * R, R)
    z_bar = model.F * quench.EffectiveFriction(DECREASING, quench.Waveform.sine(), a_T).value(1.0)
    f = quench.floquet_stability(model, z_bar)
    assert f.converged(), f.message
    assert f.termination == "converged"
    assert f.brief_report().startswith("floquet: converged — converged in ")
    assert f.kind == "sliding"
    assert f.det == pytest.approx(f.liouville, rel=LIOUVILLE_REL)
    assert f.monodromy.shape == (2, 2) and np.linalg.det(f.monodromy) == pytest.approx(f.det, rel=1e-12)
    D = quench.StabilityProblem(DECREASING, quench.Waveform.sine(), quench.SystemParams()).damping(a_T, 1.0)
    assert D > 0 and f.stable


def test_a_signal_handler_ends_a_long_run():
    # A run of 1e7 time units takes minutes; the SIGALRM handler's exception must end it within
    # 1024 integrator iterations of the alarm, as Ctrl-C (KeyboardInterrupt) would.
    from alarm import ends_on_signal
    model = quench.SimulationModel(law=STRIBECK, v0=0.05)
    model.tangential = quench.TangentialDither(quench.Waveform.sine(), 0.4, 10.0)
    ends_on_signal(lambda: quench.simulate(model, quench.SimState(), 1e7, quench.IntegratorOptions()), after=0.2)


def test_a_nan_end_time_is_named_as_not_finite():
    # before: "t_end: must not be before the initial time"
    model = quench.SimulationModel(law=STRIBECK, v0=0.05)
    with pytest.raises(quench.InputError, match=r"^t_end: .*finite") as e:
        quench.simulate(model, quench.SimState(), float("nan"))
    assert e.value.key == "t_end"

"""Basin stability from Python (single, sweep, map) against the C++ result of the same scene
([basin], [basin.sweep], [basin.map]): every run is the same computation, so the counts agree
exactly; the initial conditions are the counter-based generator's, the same in both."""
import numpy as np
import pytest

import quench
from scene_reference import LAW, ZETA, scene_outputs

V0, D_T, R_T = 0.3, 1.0, 10.0
BASIN = {"v0": V0, "t_end": 60.0, "x_range": [-0.1, 0.1], "v_range": [-0.1, 0.1], "points": 6,
         "tangential": {"waveform": "sine", "D_T": D_T, "R_T": R_T}}
OPTIONS = quench.BasinOptions(region=quench.BasinRegion(x_range=[-0.1, 0.1], v_range=[-0.1, 0.1]), points=6, t_end=60.0)


def model(v0=V0, amplitude=D_T):
    return quench.SimulationModel(law=LAW, zeta=ZETA, F=1.0, v0=v0,
                                  tangential=quench.TangentialDither(quench.Waveform.sine(), amplitude, R_T))


def counts(fractions):
    return {name: f["count"] for name, f in fractions.items()}


def test_basin_stability_matches_the_scene():
    outputs, tables = scene_outputs("basin", {"basin": BASIN})
    b = quench.basin_stability(model(), OPTIONS)
    assert b.runs == 6 and b.decided
    assert {name: f.count for name, f in b.states.items()} == counts(outputs["basin"]["states"])
    assert b.reached.count == outputs["basin"]["reached"]["count"]
    # basin.csv prints the initial conditions to 7 significant digits
    np.testing.assert_allclose(b.initial, np.column_stack([tables["basin"]["x"], tables["basin"]["v"]]), rtol=6e-7)
    assert [o.state for o in b.outcomes] == list(tables["basin"]["state"])
    # a fraction is count/n with the binomial standard error sqrt(p(1-p)/n)
    for f in b.states.values():
        if f.count:
            p = f.count / b.runs
            assert f.fraction == pytest.approx(p) and f.standard_error == pytest.approx(np.sqrt(p * (1 - p) / b.runs))
    # the same result on one thread: runs are independent of the thread count
    one = quench.basin_stability(model(), OPTIONS, threads=1)
    assert [o.state for o in one.outcomes] == [o.state for o in b.outcomes]


def test_basin_sweep_and_map_match_the_scene():
    speeds = [0.3, 0.5]
    amplitudes, map_speeds = [1.0, 6.0], [0.3, 0.6]
    scene = dict(BASIN, sweep={"parameter": "v0", "values": speeds},
                 map={"D_T_range": amplitudes, "D_T_points": 2, "v0_range": map_speeds, "v0_points": 2})
    outputs, _ = scene_outputs("basin", {"basin": scene})
    sweep = quench.basin_sweep([model(v0=v) for v in speeds], OPTIONS)
    rows = outputs["basin"]["sweep"]["rows"]
    assert len(sweep) == len(rows) == 2
    for got, row in zip(sweep, rows):
        assert got.reached.count == row["reached"]["count"]
        assert {n: f.count for n, f in got.states.items()} == counts(row["states"])
        assert got.outcomes == []  # fractions only unless keep_outcomes
    cells = [model(v0=v, amplitude=a) for a in amplitudes for v in map_speeds]  # D_T-major, as the scene
    basin_map = quench.basin_map(cells, OPTIONS)
    expected = outputs["basin"]["map"]["cells"]
    assert [c.reached.count for c in basin_map] == [c["reached"]["count"] for c in expected]
    assert any(c.reached.count > 0 for c in basin_map) and any(c.reached.count < 6 for c in basin_map)
    # cell 0 draws its own initial conditions: seed basin_cell_seed(seed, 0)
    seeded = quench.BasinOptions(region=OPTIONS.region, points=6, seed=quench.basin_cell_seed(OPTIONS.seed, 0))
    assert not np.array_equal(quench.basin_initial_conditions(seeded), quench.basin_initial_conditions(OPTIONS))


def test_basin_input_errors_name_the_field():
    with pytest.raises(quench.InputError) as e:
        quench.basin_stability(model(), quench.BasinOptions(points=0))
    assert "points" in str(e.value)
    with pytest.raises(quench.InputError) as e:
        quench.BasinRegion(x_range=[1.0])
    assert e.value.key == "x_range"


def test_a_signal_ends_a_long_basin():
    # 2000 runs to t = 5000 take minutes on two cores; the handler's exception ends the basin at
    # the next finished run
    from alarm import ends_on_signal
    long = quench.BasinOptions(region=OPTIONS.region, points=2000, t_end=5000.0)
    ends_on_signal(lambda: quench.basin_stability(model(), long))

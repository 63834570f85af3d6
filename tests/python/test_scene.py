"""quench.run_scene: the whole program from Python. Each scene kind's results are compared with what
the C++ program writes for the same scene (result.json of `quench run`), which is the reference:
run_scene must return the same numbers, not merely similar ones."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import quench

BINARY = os.environ.get("QUENCH_BINARY")
ROOT = pathlib.Path(__file__).resolve().parents[2]

SYSTEM = '[system]\nzeta = 0.005\n[friction]\nlaw = "decreasing"\nmu_s = 0.4\nmu_m = 0.29\nv_m = 0.2\n'
SCENES = {
    "pareto": '[pareto]\nharmonics = 2\npoints = 3\nstarts = 1\noptima = false\n',
    "robust": ('[optimize]\nobjective = "required_strength"\nharmonics = [2]\nnormalisation = "unit_rms"\n'
               'belt_speeds = [0.5, 1.0]\nevidence_starts = 0\n[optimize.robust]\nlaws = ["decreasing"]\n'
               'v_m = [0.15, 0.25]\n'),
    "basin": '[basin]\nv0 = 0.3\nt_end = 20.0\nx_range = [-0.1, 0.1]\nv_range = [-0.1, 0.1]\npoints = 4\n',
    "verify": ('[[waveform]]\nshape = "sine"\n[verify]\nv0 = 0.3\nR_T = [10.0]\nscan_points = 3\na_T_tol = 1e-3\n'
               'duration = 20.0\n'),
    "finite_rt": '[finite_rt]\nR_T = [10]\nharmonics = [2]\nbelt_speeds = [1.0]\na_T_max = 1.6\nrandom_starts = 0\n',
}


def cli_result(tmp_path, name, text):
    scene = tmp_path / f"{name}.toml"
    scene.write_text(text)
    subprocess.run([BINARY, "run", str(scene), "--out", str(tmp_path / "out"), "--no-plots", "-q", "--yes"],
                   check=False, capture_output=True)
    return json.loads((tmp_path / "out" / name / "result.json").read_text())


@pytest.mark.skipif(not BINARY, reason="needs QUENCH_BINARY (set by ctest)")
@pytest.mark.parametrize("name", sorted(SCENES))
def test_run_scene_returns_what_the_program_writes(tmp_path, name):
    text = f'[scene]\nname = "{name}"\n' + SYSTEM + SCENES[name]
    expected = cli_result(tmp_path, name, text)
    scene = tmp_path / "py.toml"
    scene.write_text(text)
    got = quench.run_scene(scene, write=False)
    assert got["outputs"] == expected["outputs"]
    assert got["inputs"] == expected["inputs"]
    assert got["incomplete"] == expected["incomplete"]


def test_run_scene_from_a_dict_with_numpy_tables_and_an_error_that_names_the_key(tmp_path):
    r = quench.run_scene({"scene": {"name": "d"}, "friction": {"law": "decreasing"},
                          "waveform": [{"shape": "sine"}, {"shape": "triangle"}],
                          "intervals": {"v0": [1.0]}}, write=False)
    table = r["tables"]["intervals"]
    # the decreasing law at v0 = 1: sine unstable for a_T in [0.4471, 1] (the README's figure,
    # averaging's cut a_T G_max = v0 at the top)
    assert isinstance(table["hi"], np.ndarray)
    assert table["waveform"][0] == "sine"
    assert table["hi"][0] == pytest.approx(1.0, rel=1e-9)
    with pytest.raises(quench.InputError) as e:
        quench.run_scene({"friction": {"law": "decreasing"}, "map": {"cells": [4, 4]}}, write=False)
    assert e.value.key == "map.a_T_range"
    assert "scene.toml:" in str(e.value)


def test_run_scene_writes_results_where_asked(tmp_path):
    r = quench.run_scene({"scene": {"name": "w"}, "table": {}, "waveform": [{"shape": "square"}]},
                         out=str(tmp_path), plots=False)
    written = pathlib.Path(r["written"])
    assert written == tmp_path / "w"
    assert json.loads((written / "result.json").read_text())["outputs"] == r["outputs"]


def test_run_scene_finds_a_project_scene_from_any_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = quench.run_scene("problems/default.toml", write=False)
    assert "map" in r["outputs"]
    assert not (tmp_path / "results").exists()

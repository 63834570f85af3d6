"""Design at the dither frequency you have, from Python: a small version of
problems/finite_rt_stribeck.toml (Stribeck law, belt speeds 0.02 ... 0.17, unit peak, K = 4) run
with quench.run_scene, and the required strength of each candidate drawn against R_T with
matplotlib. Notebook-style: run it top to bottom, or section by section in a notebook.

    python3 examples/python/finite_rt_study.py [OUTPUT_DIR]   # default examples/python/output/

Writes finite_rt_study.png into OUTPUT_DIR (about a minute on 2 cores).
"""
# %% Set-up: output folder, a non-interactive matplotlib backend
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import quench  # noqa: E402

out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).parent / "output"
out.mkdir(parents=True, exist_ok=True)

# %% The scene as a dict of its tables: the Fig. 10 system, three dither frequencies
scene = {
    "scene": {"name": "finite_rt_study"},
    "system": {"zeta": 0.005, "F": 1.0},
    "friction": {"law": "stribeck", "mu_s": 0.4, "mu_m": 0.29, "v_m": 0.2},
    "finite_rt": {"R_T": [2, 5, 20], "harmonics": [4], "normalisations": ["unit_peak"],
                  "belt_speed_range": [0.02, 0.17], "belt_speed_points": 4, "a_T_max": 0.5,
                  "random_starts": 0},
}
result = quench.run_scene(scene, write=False)

# %% One row per design and candidate: finite_rt.csv as NumPy columns
t = result["tables"]["finite_rt"]
names = np.array(t["candidate"])
fig, ax = plt.subplots(figsize=(7, 4.5))
for name in ("optimum", "averaging_optimum", "square", "sine", "triangle"):
    rows = names == name
    line, = ax.plot(t["R_T"][rows], t["objective"][rows], "o-", label=name)
    ax.plot(t["R_T"][rows], t["averaging_objective"][rows], "--", color=line.get_color(), lw=0.8)
ax.set_xscale("log")
ax.set_xlabel("dither frequency R_T")
ax.set_ylabel("required strength a_T (dashed: by averaging)")
ax.set_title("Stribeck law, unit peak, K = 4")
ax.legend()
fig.tight_layout()
fig.savefig(out / "finite_rt_study.png", dpi=110)

for d in result["outputs"]["finite_rt"]["designs"]:
    print(f"R_T = {d['R_T']:g}: optimum {d['objective']:.6f}, optimal: {d['optimal']}")
print("wrote", out / "finite_rt_study.png")

"""The C++ reference for the bindings' tests: a scene run by the program's own scene runner
(quench.run_scene, the code behind `quench run`), on the system and law every test shares."""
import quench

MU_S, MU_M, V_M, ZETA = 0.4, 0.29, 0.2, 0.005
LAW = quench.DecreasingLaw(MU_S, MU_M, V_M)
SYSTEM = quench.SystemParams(zeta=ZETA, F=1.0)


def scene_outputs(name, sections, waveforms=("sine",)):
    """result.json's outputs and the CSV tables of a scene with the shared system and law."""
    scene = {"scene": {"name": name}, "system": {"zeta": ZETA},
             "friction": {"law": "decreasing", "mu_s": MU_S, "mu_m": MU_M, "v_m": V_M},
             "waveform": [{"shape": w} for w in waveforms], **sections}
    r = quench.run_scene(scene, write=False)
    return r["outputs"], r["tables"]

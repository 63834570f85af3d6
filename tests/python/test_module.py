"""The module's own conventions: docstrings everywhere, enums as vocabulary strings, options
with the C++ defaults, laws kept alive by what points to them."""
import inspect
import sys

import pytest

import quench


def undocumented():
    """Public classes, methods, fields and functions whose docstring is only pybind11's signature."""
    def documented(doc, signature_line):
        lines = [l for l in (doc or "").strip().splitlines()[1 if signature_line else 0:] if l.strip()]
        return bool(lines) and lines != ["None"]

    out = []
    for name, obj in vars(quench).items():
        if name.startswith("_") or not (inspect.isclass(obj) or callable(obj)):
            continue
        if not inspect.isclass(obj):
            out += [] if documented(obj.__doc__, True) else [name]
            continue
        out += [] if documented(obj.__doc__, False) else [name]
        for member, attr in vars(obj).items():
            if member.startswith("_"):
                continue
            if isinstance(attr, property):
                out += [] if documented(attr.__doc__, False) else [f"{name}.{member}"]
            elif callable(attr) or isinstance(attr, staticmethod):
                out += [] if documented(getattr(obj, member).__doc__, True) else [f"{name}.{member}()"]
    return out


def test_everything_public_has_a_docstring():
    assert undocumented() == []
    assert "quench" in quench.__doc__


def test_options_start_from_the_cpp_defaults():
    # defaults of include/quench/optimize/optimize.hpp, stability.hpp and simulate.hpp
    o = quench.OptimizerOptions()
    assert (o.harmonics, o.objective, o.solver, o.algorithm, o.start) == (8, "gmax", "nlopt", "slsqp", "sine")
    assert o.constraints.normalisation == "unit_peak" and o.min_G_max is None
    s = quench.SystemParams()
    assert (s.zeta, s.F) == (0.005, 1.0)
    assert quench.IntegratorOptions().method == "taylor"
    # positional fields in declaration order, like the C++ aggregate
    assert (quench.Window(0, 1.5, 0, 3).a_hi, quench.Window(0, 1.5, 0, 3).v_hi) == (1.5, 3)
    # nested options are references: setting a member changes the owner
    o.constraints.normalisation = "unit_rms"
    assert o.constraints.normalisation == "unit_rms"


def test_enums_take_their_vocabulary_names_only():
    with pytest.raises(quench.InputError, match=r"^unknown value 'lbfgs' \(valid: slsqp, mma, cobyla, multistart\)$"):
        quench.OptimizerOptions(algorithm="lbfgs")
    with pytest.raises(TypeError):
        quench.OptimizerOptions(algorithm=1)


def test_a_law_lives_as_long_as_what_points_to_it():
    law = quench.DecreasingLaw(0.4, 0.29, 0.2)
    before = sys.getrefcount(law)
    model = quench.SimulationModel(law=law, v0=1.0)
    context = quench.ObjectiveContext()
    context.law = law
    assert sys.getrefcount(law) == before + 2
    assert model.law is law

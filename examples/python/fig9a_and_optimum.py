"""Fig. 9a (decreasing-law stability map, unit-amplitude sine, triangle and square dither) and
one optimum (the unit-peak G_max optimum of problems/opt_a_peak_gmax.toml at K = 8), through the
Python module. Notebook-style: run it top to bottom, or section by section in a notebook.

    python3 examples/python/fig9a_and_optimum.py [OUTPUT_DIR]   # default examples/python/output/

Writes fig9a_map.png, fig9a_D_triangle.png and optimum_gmax_K8.png into OUTPUT_DIR.
"""
# %% Set-up: output folder, a non-interactive matplotlib backend
import pathlib
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import quench  # noqa: E402

out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).parent / "output"
out.mkdir(parents=True, exist_ok=True)
started = time.perf_counter()

# %% The scene of problems/fig9a_decreasing_map.toml: [system], [friction], [[waveform]]
system = quench.SystemParams(zeta=0.005, F=1.0)
law = quench.make_friction_law("decreasing", mu_s=0.4, mu_m=0.29, v_m=0.2)
waveforms = {name: getattr(quench.Waveform, name)().normalised("unit_peak") for name in ("sine", "triangle", "square")}
problems = {name: quench.StabilityProblem(law, w, system) for name, w in waveforms.items()}

# %% [thresholds] and [intervals]: v_2^D (45), and the unstable a_T at v0 = 1 (paper: triangle 0.54-1.27)
print(f"v_2^D = {quench.decreasing_v2(law, system):.6f}")
for name, p in problems.items():
    intervals = ", ".join(f"[{i.lo:.4f}, {i.hi:.4f}]" for i in p.unstable_a_T(1.0, 0.0, 2.0))
    print(f"{name:8s} unstable a_T at v0 = 1: {intervals}")

# %% [map]: the unstable region {D < 0} in the (a_T, v0) plane, its boundaries and exact area
window = quench.Window(a_lo=0.0, a_hi=1.5, v_lo=0.0, v_hi=3.0)
a_T = np.linspace(window.a_lo, window.a_hi, 200)  # boundary_points = 200


def band(problem):
    """Lower and upper boundary of the (single) unstable v0 interval at each a_T (NaN if none)."""
    lo, hi = np.full_like(a_T, np.nan), np.full_like(a_T, np.nan)
    for i, a in enumerate(a_T):
        intervals = problem.unstable_v0(a, window.v_lo, window.v_hi)
        if intervals:
            lo[i], hi[i] = intervals[0].lo, intervals[-1].hi
    return lo, hi


fig, ax = plt.subplots(figsize=(8, 5))
for (name, p), colour, style in zip(problems.items(), ("#9400d3", "#009e73", "#56b4e9"), ("-", "--", ":")):
    lo, hi = band(p)
    area = p.unstable_area(window)
    ax.fill_between(a_T, lo, hi, color=colour, alpha=0.2, label=f"unstable, {name} (area {area.area:.4f})")
    ax.plot(a_T, lo, style, color=colour)
    ax.plot(a_T, hi, style, color=colour)
ax.set(xlim=(window.a_lo, window.a_hi), ylim=(window.v_lo, window.v_hi), xlabel="dither strength $a_T$",
       ylabel="belt speed $v_0$", title="Fig. 9a: decreasing-law stability map, unit amplitude")
ax.grid(alpha=0.3)
ax.legend(loc="upper left")
fig.tight_layout()
fig.savefig(out / "fig9a_map.png", dpi=120)
plt.close(fig)

# %% The map's heatmap for the triangle: D on 50 x 50 cell centres (cells = [50, 50])
m = problems["triangle"].map(window, 50, 50)
fig, ax = plt.subplots(figsize=(7, 5))
limit = np.abs(m.D).max()
mesh = ax.pcolormesh(m.a_T, m.v0, m.D.T, cmap="RdBu", vmin=-limit, vmax=limit, shading="nearest")
ax.contour(m.a_T, m.v0, m.D.T, levels=[0.0], colors="k", linewidths=1)
fig.colorbar(mesh, ax=ax, label="$D = 2\\zeta + F\\bar\\mu'(v_0)$")
ax.set(xlabel="dither strength $a_T$", ylabel="belt speed $v_0$",
       title=f"triangle: D < 0 on {100 * m.unstable_fraction:.1f}% of the cells")
fig.tight_layout()
fig.savefig(out / "fig9a_D_triangle.png", dpi=120)
plt.close(fig)

# %% One optimum: the best K = 8 waveform for G_max under |g| <= 1, with its certificate
options = quench.OptimizerOptions(harmonics=8, objective="gmax",
                                  constraints=quench.WaveformConstraints(normalisation="unit_peak"))
result = quench.optimize_waveform(options)
certificate = quench.certify(options, quench.ObjectiveContext(), result.b, result.objective)
series = quench.Waveform.square_series(8).normalised("unit_peak")  # Gibbs overshoot removed
print(result.summary.brief_report())
print(f"G_max optimum {result.objective:.6f} (certificate: {certificate.kind}, gap {certificate.gap:.2e}); "
      f"square series {series.G_max():.6f}; square wave {np.pi / 2:.6f}")

t = np.linspace(0.0, 2 * np.pi, 1001)
fig, ax = plt.subplots(figsize=(8, 4.5))
ax.plot(t, quench.Waveform.fourier(result.b).g(t), label=f"optimum K = 8, $G_{{max}}$ = {result.objective:.4f}")
ax.plot(t, series.g(t), "--", label=f"square series K = 8 (unit peak), $G_{{max}}$ = {series.G_max():.4f}")
ax.plot(t, quench.Waveform.square().g(t), ":", color="grey", label="square wave, $G_{max} = \\pi/2$")
ax.set(xlabel="dither phase $R_T t$", ylabel="$g$", title="Unit-peak optimum of $G_{max}$ (opt_a_peak_gmax)")
ax.grid(alpha=0.3)
ax.legend(loc="center left", bbox_to_anchor=(0.05, 0.5))
fig.tight_layout()
fig.savefig(out / "optimum_gmax_K8.png", dpi=120)
plt.close(fig)

print(f"wrote {', '.join(sorted(p.name for p in out.glob('*.png')))} to {out} in {time.perf_counter() - started:.1f} s")

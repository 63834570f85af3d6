#!/usr/bin/env bash
# Runs a small sweep scene in one process and under mpirun with 2 and 3 ranks, and compares every
# file written (timings.json aside: wall times) byte for byte. Usage: mpi_compare.sh QUENCH MPIEXEC
set -euo pipefail
quench=$1
mpiexec=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A D_T sweep of [simulate] (Fig. 11's law, short runs, every output) with its long-run and
# growth-rate bisections and its Floquet orbits and their bisections, the simulated boundary
# searches of [verify], then the basin of steady sliding, its sweep over the belt speed and its
# (D_T, v0) map: every distributed phase. t_end = 250 leaves the undithered runs a tail long
# enough for a long-run verdict, so the scene is complete (exit 0).
cat >"$work/mpi_sweep.toml" <<'TOML'
[scene]
name = "mpi_sweep"
[system]
zeta = 0.05
[friction]
law = "decreasing"
mu_s = 1.0
mu_m = 0.5
v_m = 0.5
[[waveform]]
shape = "triangle"
[simulate]
effects = ["damping", "friction", "tangential_dither"]
t_end = 250.0
initial = "rest"
v0 = [0.5, 1.5]
[simulate.tangential]
waveform = "triangle"
D_T_range = [0.0, 8.0]
D_T_points = 5
R_T = 10.0
[simulate.outputs]
series = true
poincare = true
stick_fraction = true
frequency = true
dither_power = true
energy = true
verdict = true
floquet = true
[verify]
waveform = ["triangle"]
v0 = [1.5]
R_T = [10, 20]
a_T_range = [0.0, 1.2]
scan_points = 6
a_T_tol = 1e-2
duration = 60.0
[basin]
v0 = 1.5
t_end = 200.0
x_range = [-2.0, 2.0]
v_range = [0.0, 2.0]
points = 40
reached = ["steady_sliding", "decaying"]
[basin.tangential]
waveform = "triangle"
D_T = 2.0
R_T = 10.0
[basin.sweep]
parameter = "v0"
range = [1.1, 2.0]
range_points = 4
[basin.map]
D_T_range = [0.0, 4.0]
D_T_points = 3
v0_range = [1.1, 2.0]
v0_points = 2
TOML
"$quench" run "$work/mpi_sweep.toml" --no-plots --quiet --out "$work/one" >"$work/one.log"
# As root in CI containers, and more ranks than cores.
flags=(--allow-run-as-root --oversubscribe)
for n in 2 3; do
  "$mpiexec" "${flags[@]}" -np "$n" "$quench" run "$work/mpi_sweep.toml" --no-plots --out "$work/np$n" >"$work/np$n.log"
  diff -r -x timings.json "$work/one" "$work/np$n"
  # Rank 0 alone prints: the summary once.
  [ "$(grep -c '^scene mpi_sweep' "$work/np$n.log")" -eq 1 ] || { cat "$work/np$n.log"; exit 1; }
  echo "mpirun -np $n: every file identical to the single-process run"
done

# A scene every rank refuses alike: the error once (rank 0), exit 2, no abort and no interrupt
# message (before: the error twice, "interrupted, stopping" and MPI_ABORT's banner).
printf '[system]\nzetta = 0.01\n[[waveform]]\nshape = "sine"\n[table]\n' >"$work/bad.toml"
status=0
"$mpiexec" "${flags[@]}" -np 2 "$quench" run "$work/bad.toml" --out "$work/bad" >"$work/bad.log" 2>&1 || status=$?
[ "$status" -eq 2 ] || { cat "$work/bad.log"; echo "bad scene under mpirun: exit $status, not 2"; exit 1; }
[ "$(grep -c "^error: .*key 'system.zetta'" "$work/bad.log")" -eq 1 ] || { cat "$work/bad.log"; exit 1; }
! grep -q -e "interrupted" -e "MPI_ABORT" "$work/bad.log" || { cat "$work/bad.log"; exit 1; }
echo "mpirun -np 2, a bad scene: one error line, exit 2"

# The integrator's and verifier's accuracy studies, whose runs are distributed too: the same
# settings, values and errors (columns 1-4; the times and notes with times differ by nature).
for layer in integrator verifier; do
  "$quench" accuracy --quick --only "$layer" --no-plots --out "$work/acc1" >/dev/null
  "$mpiexec" "${flags[@]}" -np 2 "$quench" accuracy --quick --only "$layer" --no-plots --out "$work/acc2" >/dev/null
  for f in "$work/acc1/$layer"_*.csv; do
    diff <(cut -d, -f1-4 "$f") <(cut -d, -f1-4 "$work/acc2/$(basename "$f")")
  done
  echo "mpirun -np 2: the $layer accuracy studies' values and errors identical to the single-process run"
done

# SIGINT to mpirun during a long sweep: every rank stops (rank 0 aborts them after its clean-up),
# nothing is written and no staging folder is left behind.
sed -e 's/^points = 40$/points = 40000/' -e 's/^t_end = 200.0$/t_end = 1000.0/' "$work/mpi_sweep.toml" >"$work/long.toml"
mkdir "$work/long"
"$mpiexec" "${flags[@]}" -np 2 "$quench" run "$work/long.toml" --no-plots --yes --quiet --out "$work/long" \
  >"$work/long.log" 2>&1 &
launcher=$!
sleep 3
kill -INT "$launcher"
status=0
wait "$launcher" || status=$?
[ "$status" -ne 0 ] || { echo "interrupted mpirun exited 0"; exit 1; }
grep -q "interrupted" "$work/long.log" || { cat "$work/long.log"; exit 1; }
[ -z "$(ls -A "$work/long")" ] || { ls -la "$work/long"; exit 1; }
echo "mpirun -np 2 interrupted: exit $status, nothing written"

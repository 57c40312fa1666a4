#!/usr/bin/env bash
# The distributed paths end to end, under `mpirun --oversubscribe -n K` (label `mpi`), in four
# parts that CTest runs as tests of their own (mpi_program_<part>):
# identical:
#   * natgrad check prints the same report, byte for byte (JSON: shortest round-trip numbers),
#     without MPI and on 1, 2 and 3 ranks, for passes (GPOMDP; eNAC's consistency) and an
#     inconclusive verdict (REINFORCE on an MDP, too small a budget), with the verdict's exit
#     code (a failing verdict's bits: mpi_verdicts_test);
#   * a calibration run (check --repetitions) counts the same verdicts for any rank count, and
#     its planted bias fails every repetition;
#   * natgrad learn cartpole writes the same CSV and JSON, and natgrad report --quick the same
#     CSV files, summary.json and page, without MPI and on 1, 2, 3 ranks;
# refusals:
#   * a report directory only rank 0 can refuse ends the job once, with exit code 2;
#   * bad input is refused once, with exit code 2, and commands that are not distributed refuse
#     more than one rank;
# faults:
#   * a rank that throws, aborts or segfaults in a batch of a check or a policy of an experiment
#     ends the job on every rank with a message naming the rank and the batch or policy, and
#     leaves no output file behind; so does a rank of learn cartpole or report killed by a
#     signal mid-run (no CSV, no report, no staging directory);
#   * SIGINT to mpirun ends every rank with nothing written; a stopped rank stalls the job
#     until the launcher's time limit (--timeout) ends it;
# petsc (natgrad built with PETSc; PYTHON compares the numbers):
#   * natgrad reference mdp --solver petsc on 1, 2, 3 ranks agrees with UMFPACK's
#     references to 1e-10 relative (an iterative solve: not bit for bit across rank counts);
#     PETSc's refusals exit 2 in its words, and its printing stays off stdout.
# Every part but the faults runs jobs whose ranks all end by themselves: without Open MPI's grace
# period between SIGTERM and SIGKILL, which mpirun waits out (1 s) after any non-zero exit.
#   mpi_test.sh PART NATGRAD MPI_FAULT_PROBE MPIEXEC [PYTHON]
set -uo pipefail
part=$1 natgrad=$2 probe=$3 mpiexec=$4 python=${5:-}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# check NAME EXPECTED_CODE ARGS…: the same stdout without MPI and on 1, 2, 3 ranks.
check() {
  local name=$1 expected=$2
  shift 2
  "$natgrad" check "$@" --json > "$work/$name.alone" 2> "$work/$name.err"
  local code=$?
  [[ $code == "$expected" ]] || fail "$name: exit code $code without MPI, expected $expected: $(cat "$work/$name.err")"
  for ranks in 1 2 3; do
    "$mpiexec" --oversubscribe -n "$ranks" "$natgrad" check "$@" --json > "$work/$name.$ranks" 2> "$work/$name.err"
    code=$?
    [[ $code == "$expected" ]] || fail "$name: exit code $code on $ranks ranks, expected $expected"
    cmp -s "$work/$name.alone" "$work/$name.$ranks" ||
      fail "$name: the report on $ranks ranks differs from one process's: $(diff "$work/$name.alone" "$work/$name.$ranks" | head -5)"
  done
  grep -q '"estimator"' "$work/$name.alone" || fail "$name: no report"
}

# learn NAME ARGS…: natgrad learn cartpole writes the same CSV and JSON without MPI and on 1, 2,
# 3 ranks (the policies' runs shared over the ranks).
learn() {
  local name=$1
  shift
  "$natgrad" learn cartpole "$@" --json --out "$work/$name.alone.csv" > "$work/$name.alone.json" 2> "$work/$name.err" ||
    fail "$name without MPI: $(cat "$work/$name.err")"
  for ranks in 1 2 3; do
    "$mpiexec" --oversubscribe -n "$ranks" "$natgrad" learn cartpole "$@" --json --out "$work/$name.$ranks.csv" \
      > "$work/$name.$ranks.json" 2> "$work/$name.err" || fail "$name on $ranks ranks: $(cat "$work/$name.err")"
    for ext in csv json; do
      cmp -s "$work/$name.alone.$ext" "$work/$name.$ranks.$ext" ||
        fail "$name: the $ext on $ranks ranks differs from one process's: $(diff "$work/$name.alone.$ext" "$work/$name.$ranks.$ext" | head -5)"
    done
  done
  grep -q '"termination"' "$work/$name.alone.json" && [[ $(wc -l < "$work/$name.alone.csv") -gt 5 ]] ||
    fail "$name: no traces"
}

rank1_of() {  # the pid of rank 1 among the processes running "$natgrad $1"
  local pid
  for pid in $(pgrep -f "^$natgrad $1"); do
    tr '\0' '\n' < "/proc/$pid/environ" 2> /dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && echo "$pid"
  done
}

kill_rank1_after() {  # SECONDS COMMAND: SIGSEGV to rank 1 of the running COMMAND
  sleep "$1"
  local pid
  pid=$(rank1_of "$2")
  [[ -n $pid ]] && kill -SEGV "$pid"
}

identical() {
  check gpomdp_pass 0 --estimator gpomdp --horizon 5 --system "$repo/verify/tests/mpi/double_integrator.json" \
    --theta -1,-0.5,-2 --tolerance 0.2 --seed 4 --max-episodes 400000
  check enac_consistent 0 --estimator enac --horizon 5 --system "$repo/verify/tests/mpi/double_integrator.json" \
    --theta -1,-0.5,-2 --tolerance 0.2 --batch-sizes 10,20 --seed 5 --max-episodes 1000000
  # Without the control variates (with them this budget decides it).
  check reinforce_mdp_inconclusive 4 --estimator reinforce --horizon 4 --model "$repo/docs/examples/two_state_mdp.json" \
    --tolerance 0.01 --seed 6 --max-episodes 100000 --control-variates off

  # A calibration run: the same counts and seeds without MPI and on 1, 2, 3 ranks; the planted
  # bias (estimates scaled by 1 + δ) fails every time.
  check calibration 0 --estimator gpomdp --horizon 5 --system "$repo/verify/tests/mpi/double_integrator.json" \
    --theta -1,-0.5,-2 --tolerance 0.3 --false-failure-rate 0.1 --false-pass-rate 0.1 --seed 100 --repetitions 24
  grep -q '"fail_seeds"' "$work/calibration.alone" || fail "calibration: no counts"
  check calibration_biased 0 --estimator gpomdp --horizon 5 --system "$repo/verify/tests/mpi/double_integrator.json" \
    --theta -1,-0.5,-2 --tolerance 0.3 --false-failure-rate 0.1 --false-pass-rate 0.1 --seed 100 --repetitions 24 \
    --scale-estimate 1.3
  grep -q '"fail": 24,' "$work/calibration_biased.alone" || fail "calibration with a planted bias: not 24 fails: $(head -8 "$work/calibration_biased.alone")"

  learn nac_paired --method nac --policies 7 --minutes 1 --paired --seed 2
  learn vanilla_grid --method vanilla --policies 5 --minutes 1
  learn enac --method enac --policies 5 --minutes 1 --seed 3 --noise-scale 0.5

  # natgrad report --quick: the same CSV files, summary.json, index.html and gnuplot scripts on
  # 2 and 3 ranks as in one process (figure 2 and the noise sweep shared over the ranks).
  "$natgrad" report --quick --out "$work/report.alone" > /dev/null 2> "$work/err" || fail "report: $(tail -3 "$work/err")"
  for ranks in 2 3; do
    "$mpiexec" --oversubscribe -n "$ranks" "$natgrad" report --quick --out "$work/report.$ranks" > "$work/out" 2> "$work/err" ||
      fail "report on $ranks ranks: $(tail -3 "$work/err")"
    [[ $(grep -c "^report written to" "$work/out") == 1 ]] || fail "report on $ranks ranks: not one summary line"
    diff -r -q -x '*.png' -x '*.svg' "$work/report.alone" "$work/report.$ranks" > "$work/diff" ||
      fail "report on $ranks ranks differs: $(head -5 "$work/diff")"
  done
}

refusals() {
  # A directory only rank 0 can refuse (a file in its place) ends the whole job, once, with 2.
  touch "$work/not_a_directory"
  timeout 120 "$mpiexec" --oversubscribe -n 2 "$natgrad" report --quick --out "$work/not_a_directory" > "$work/out" 2> "$work/err"
  code=$?
  [[ $code == 2 && $(grep -c "^natgrad: .*not_a_directory" "$work/err") == 1 ]] ||
    fail "report into a file on 2 ranks: exit code $code, $(head -c 600 "$work/err")"

  # Bad input: one message, exit code 2; a command that is not distributed refuses 2 ranks.
  "$mpiexec" --oversubscribe -n 2 "$natgrad" check --estimator nac --horizon 5 > "$work/out" 2> "$work/err"
  code=$?
  [[ $code == 2 ]] || fail "a bad --estimator: exit code $code, expected 2"
  [[ $(grep -c "^natgrad: --estimator: must be reinforce, gpomdp or enac, got 'nac'" "$work/err") == 1 ]] ||
    fail "a bad --estimator: not refused exactly once: $(cat "$work/err")"
  [[ ! -s "$work/out" ]] || fail "a bad --estimator printed output"
  "$mpiexec" --oversubscribe -n 2 "$natgrad" reference lq > "$work/out" 2> "$work/err"
  code=$?
  [[ $code == 2 ]] && grep -q "reference lq: runs in one process, not on 2 MPI ranks" "$work/err" ||
    fail "reference lq on 2 ranks: exit code $code, $(cat "$work/err")"
}

faults() {
  # A rank killed by a signal in the middle of the program's run ends the job, and leaves neither
  # the CSV (learn cartpole: rank 1 dies inside a policy's run, and says so) nor the report or its
  # staging directory (report: rank 0 is stopped by the launcher and cleans up).
  kill_rank1_after 3 "learn cartpole" &
  "$mpiexec" --oversubscribe -n 2 "$natgrad" learn cartpole --method nac --paired --policies 2000 \
    --out "$work/killed.csv" > /dev/null 2> "$work/err"
  code=$?
  wait
  [[ $code != 0 ]] || fail "learn cartpole with rank 1 killed exited 0"
  grep -q "natgrad: rank 1 of 2 died of signal 11 in policy [0-9]" "$work/err" ||
    fail "learn cartpole with rank 1 killed: no message naming rank 1 and its policy: $(head -c 600 "$work/err")"
  compgen -G "$work/killed.csv*" > /dev/null && fail "learn cartpole with rank 1 killed left $(ls "$work"/killed.csv*)"
  kill_rank1_after 4 "report" &
  "$mpiexec" --oversubscribe -n 2 "$natgrad" report --out "$work/killed_report" > /dev/null 2> "$work/err"
  code=$?
  wait
  [[ $code != 0 ]] || fail "report with rank 1 killed exited 0"
  compgen -G "$work/*killed_report*" > /dev/null && fail "report with rank 1 killed left $(ls -d "$work"/*killed_report*)"
  compgen -G "$work/.killed_report*" > /dev/null && fail "report with rank 1 killed left $(ls -d "$work"/.killed_report*)"

  # The probe's rank 1 meets a fault's rank 1 meets one in batch 13 (the second round of 8 rows) or policy 13.
  for kind in batches policies; do
    noun=batch
    [[ $kind == policies ]] && noun=policy
    for mode in throw abort segv; do
      rm -f "$work/sample"
      "$mpiexec" --oversubscribe -n 3 "$probe" "$kind" "$mode" 1 13 "$work/sample" > "$work/out" 2> "$work/err"
      code=$?
      [[ $code != 0 ]] || fail "$kind $mode: the job exited 0"
      case $mode in
        throw) grep -q "mpi_fault_probe: $noun 13 (rank 1 of 3): planted fault" "$work/err" ;;
        abort) grep -q "natgrad: rank 1 of 3 died of signal 6 in $noun 13" "$work/err" ;;
        segv) grep -q "natgrad: rank 1 of 3 died of signal 11 in $noun 13" "$work/err" ;;
      esac || fail "$kind $mode: no message naming rank 1 and $noun 13: $(head -c 600 "$work/err")"
      [[ ! -e "$work/sample" && ! -e "$work/sample.partial" ]] || fail "$kind $mode: an output file was left"
    done
    # The control: without a fault the probe completes and writes its work.
    "$mpiexec" --oversubscribe -n 3 "$probe" "$kind" throw 1 99 "$work/sample" > /dev/null 2>&1 &&
      [[ -s "$work/sample" ]] || fail "the $kind probe without a fault did not write its work"
  done

  # Ctrl-C and a stopped rank. A check that would run for minutes (tolerance 0.001):
  long_check=(check --estimator gpomdp --horizon 5 --system "$repo/verify/tests/mpi/double_integrator.json"
    --theta -1,-0.5,-2 --tolerance 0.001 --max-episodes 1000000000000 --json)
  # SIGINT to mpirun: Open MPI forwards SIGTERM to every rank, each ends as natgrad does on
  # SIGTERM (nothing written), and mpirun exits non-zero (1, its own code) within a second.
  "$mpiexec" --oversubscribe -n 2 "$natgrad" "${long_check[@]}" > "$work/out" 2> "$work/err" &
  launcher=$!
  sleep 2
  kill -INT "$launcher"
  started=$SECONDS
  wait "$launcher"; rc=$?
  ((rc != 0 && SECONDS - started <= 5)) && [[ ! -s "$work/out" ]] &&
    grep -q "interrupted (SIGTERM): no output was written" "$work/err" ||
    fail "SIGINT to mpirun: exit $rc after $((SECONDS - started)) s, stdout $(wc -c < "$work/out") bytes"
  # A stopped rank (SIGSTOP, a debugger): MPI has no timeout, so the others wait in the next
  # exchange for as long as it stays stopped; the launcher's time limit ends the job. A check
  # that takes T s on 2 ranks is still running T + 2 s after rank 1 stopped, and --timeout ends it
  # (without the control variates, which would decide it within a second).
  short_check=(check --estimator gpomdp --horizon 5 --system "$repo/verify/tests/mpi/double_integrator.json"
    --theta -1,-0.5,-2 --tolerance 0.03 --max-episodes 1000000000000 --json --control-variates off)
  started=$SECONDS
  "$mpiexec" --oversubscribe -n 2 "$natgrad" "${short_check[@]}" > /dev/null 2>&1 || fail "the short check failed"
  control=$((SECONDS - started + 1))
  "$mpiexec" --oversubscribe --timeout $((2 * control + 4)) -n 2 "$natgrad" "${short_check[@]}" \
    > "$work/out" 2> "$work/err" &
  launcher=$!
  sleep 1
  stopped=0
  for pid in $(pgrep -f "natgrad check --estimator gpomdp --horizon 5 --system"); do
    grep -qz '^OMPI_COMM_WORLD_RANK=1$' "/proc/$pid/environ" 2>/dev/null && kill -STOP "$pid" && stopped=1
  done
  ((stopped)) || fail "rank 1 of the short check was not found to stop"
  sleep $((control + 2))
  kill -0 "$launcher" 2>/dev/null || fail "the check with a stopped rank ended within $((control + 3)) s"
  wait "$launcher"; rc=$?
  ((rc != 0)) && [[ ! -s "$work/out" ]] || fail "a stopped rank under --timeout: exit $rc"
  pkill -KILL -f "natgrad check --estimator gpomdp --horizon 5 --system" 2>/dev/null
}

petsc() {
  # The PETSc solver from the command line, against UMFPACK's references of the same MDP.
  model="$repo/docs/examples/two_state_mdp.json"
  "$natgrad" reference mdp --model "$model" --json > "$work/umfpack.json" || fail "reference mdp (umfpack)"
  for ranks in 1 2 3; do
    "$mpiexec" --oversubscribe -n "$ranks" "$natgrad" reference mdp --model "$model" --solver petsc \
      --json > "$work/petsc.json" 2> "$work/err" || fail "reference mdp --solver petsc on $ranks ranks: $(cat "$work/err")"
    "$python" - "$work/umfpack.json" "$work/petsc.json" <<'PY' || fail "PETSc on $ranks ranks differs from UMFPACK"
import json, sys
import numpy as np
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for key in ("J", "grad", "fisher", "V", "state_distribution", "natural_gradient"):
    x, y = np.asarray(a[key], float), np.asarray(b[key], float)
    gap = np.linalg.norm(x - y) / np.linalg.norm(x)
    if not gap <= 1e-10:
        sys.exit(f"{key}: relative gap {gap:.3g} > 1e-10")
PY
  done
  "$mpiexec" --oversubscribe -n 2 "$natgrad" reference mdp --model "$model" > /dev/null 2> "$work/err"
  grep -q -- "--solver umfpack: runs in one process, not on 2 MPI ranks" "$work/err" ||
    fail "umfpack on 2 ranks was not refused: $(cat "$work/err")"
  # PETSc's options are the user's input: an unknown method or a solve that cannot converge
  # within them exits 2 in PETSc's words, without its traceback; what PETSc prints (-help,
  # -ksp_view) goes to stderr, so that stdout holds natgrad's JSON alone.
  petsc=("$natgrad" reference mdp --model "$model" --solver petsc --json --petsc-options)
  "${petsc[@]}" "-ksp_type nonsense" > "$work/out" 2> "$work/err"; rc=$?
  [[ $rc -eq 2 && ! -s "$work/out" ]] && grep -q "Unable to find requested KSP type nonsense" "$work/err" &&
    ! grep -q "PETSC ERROR" "$work/err" || fail "an unknown -ksp_type: exit $rc, $(head -c 400 "$work/err")"
  "${petsc[@]}" "-ksp_max_it 0" > "$work/out" 2> "$work/err"; rc=$?
  [[ $rc -eq 2 ]] && grep -q "did not converge (DIVERGED_ITS" "$work/err" ||
    fail "a solve stopped at 0 iterations: exit $rc, $(head -c 400 "$work/err")"
  for option in -help -ksp_view; do
    "${petsc[@]}" "$option" > "$work/out" 2> "$work/err" && "$python" -c \
      'import json, sys; json.load(open(sys.argv[1]))' "$work/out" && [[ -s "$work/err" ]] ||
      fail "with $option stdout is not natgrad's JSON alone: $(head -c 300 "$work/out")"
  done
}

case $part in
  identical | refusals | faults | petsc) ;;
  *) echo "mpi_test.sh: unknown part '$part' (identical, refusals, faults or petsc)" >&2; exit 2 ;;
esac
[[ $part == faults ]] || export OMPI_MCA_odls_base_sigkill_timeout=0
"$part"
((failures == 0)) && echo "mpi_test: all passed" || { echo "mpi_test: $failures failure(s)"; exit 1; }

#!/usr/bin/env bash
# The CLI's contract: valid runs exit 0 with the documented keys; bad input exits 2 with a
# message naming the value and the rule, and prints nothing on stdout.
set -u
natgrad=$1
source_dir=$2
failures=0

source "$(dirname "${BASH_SOURCE[0]}")/outcome.sh"

expect() {  # expect CODE PATTERN ARGS...: exit code CODE, stderr+stdout matching PATTERN
  local code=$1 pattern=$2
  shift 2
  local out err rc outcome
  out=$(timeout 120 "$natgrad" "$@" 2>/tmp/natgrad_cli_err.$$); rc=$?
  err=$(cat /tmp/natgrad_cli_err.$$)
  outcome=$(classify_outcome "$code" "$rc" "$pattern" "$out" "$err")
  record "$(surface_of "$@")" "$outcome"
  if [[ $outcome != clean ]]; then
    echo "FAIL ($outcome): natgrad $* exited $rc, expected $code and /$pattern/: $out$err"
    failures=$((failures + 1))
  fi
}

# The classifier's power: each kind of bad outcome is named (a hang, a crash, a sanitizer's
# report, a wrong exit code, a non-finite number, stdout on an error, a misleading message).
for planted in "hang|2|124|x||-" "crash|2|139|x||-" "crash|2|2|x||==1==ERROR: AddressSanitizer" \
  "wrong-exit|2|1|x||x" "garbage|0|0|J|J: nan|-" "garbage|0|0|J|J: -inf|-" "garbage|2|2|x|J: 1|x" \
  "misleading|2|2|rule||other words" "clean|2|2|rule||the rule" "clean|0|0|info|information: 1|-"; do
  IFS='|' read -r kind code rc pattern out err <<<"$planted"
  got=$(classify_outcome "$code" "$rc" "$pattern" "$out" "$err")
  [[ $got == "$kind" ]] || { echo "FAIL: classify_outcome $planted gave $got"; failures=$((failures + 1)); }
done

expect 0 '"K_opt": \[\[0.28994' reference lq --json
expect 0 '"compatible_w"' reference lq --json
expect 0 '"J": 75.6525' reference lq --json
expect 0 '"K_opt": \[\[5.740' reference lq --gamma 0.99 --json
expect 0 '"horizon": 100' reference lq --horizon 100 --gamma 1 --json
expect 0 '"J_opt": null' reference lq --horizon 100 --gamma 1 --json
expect 0 '"J": 75.6525' reference lq --system "$source_dir/docs/examples/cartpole.json" --theta 10,15,-90,-25,0 --json
expect 0 '^J: ' reference lq
expect 0 'usage: natgrad reference lq' reference lq --help
expect 2 'theta .* must have length 5, got 2' reference lq --theta 1,2
expect 2 '--theta: must be a finite number, got .abc' reference lq --theta 1,abc,3,4,5
expect 2 'rho\(A\+BK\) = 1.03184 must be below 1/sqrt\(gamma\) = 1.02598' reference lq --theta 100,15,-90,-25,0
expect 2 'gamma must lie in \(0, 1\], got 1.5' reference lq --gamma 1.5
expect 2 'needs gamma < 1' reference lq --gamma 1
expect 2 '--horizon: must be an integer, got .x' reference lq --horizon x
expect 2 'horizon: must be an integer in \[0, 10000000\], got -3' reference lq --horizon -3
expect 2 'unknown argument .--bogus' reference lq --bogus
expect 2 '--gamma: needs a value' reference lq --gamma
# --fields keeps the named keys alone, in the order computed.
fields_out=$("$natgrad" reference lq --fields grad,J --json)
[[ $(grep -oE '^  "[A-Za-z_]+"' <<<"$fields_out" | tr -d ' "' | paste -sd, -) == "J,grad" ]] ||
  { echo "FAIL: reference lq --fields grad,J printed: $fields_out"; failures=$((failures + 1)); }
expect 2 "--fields: unknown field 'Jx'; known: system, gamma" reference lq --fields J,Jx
# Only what is asked is computed: at gamma = 5e-324 the Riccati solve (K_opt) fails, J does not.
expect 0 '^J: 10.5036' reference lq --gamma 5e-324 --fields J
expect 2 '/nonexistent.json: cannot read the system file: No such file or directory' reference lq --system /nonexistent.json
expect 2 '/tmp: cannot read the system file: it is a directory' reference lq --system /tmp
# Reads are bounded: a device or pipe is read no further than its first character when that
# cannot start an object, and never past the format's stated size.
expect 2 '/dev/zero: malformed JSON at line 1, column 1' reference lq --system /dev/zero
expect 2 '/dev/urandom: (malformed JSON|cannot read the system file: longer than)' reference lq --system /dev/urandom
expect 2 '/dev/zero: malformed JSON at line 1, column 1' reference mdp --model /dev/zero
expect 2 '/proc/self/mem: cannot read the system file: Input/output error' reference lq --system /proc/self/mem
expect 2 'cannot read the system file: longer than the 256 MiB a system file may have' reference lq --system <(yes '{')
# Keys are echoed with control characters escaped: no escape sequence reaches the terminal.
printf '{"A\\u001b[31m\\u0000Z": 1}' >/tmp/natgrad_cli_keys.$$
expect 2 'A\\x1B\[31m\\x00Z: unknown key' reference lq --system /tmp/natgrad_cli_keys.$$
rm -f /tmp/natgrad_cli_keys.$$
expect 2 'usage: natgrad <command>'  # bare natgrad: usage on stderr, exit 2
OMP_NUM_THREADS=100000 expect 2 'OMP_NUM_THREADS=100000: each level must be a thread count of at most 1024' \
  learn cartpole --method natural --policies 2 --minutes 0.1
expect 2 'learn arm +eNAC'
expect 0 'report  ' --help
expect 2 'unknown command' frobnicate

expect 0 'within 1% of J\* by 10 minutes' learn cartpole --method natural --policies 2 --minutes 0.5
expect 0 '"fraction_within_1pct_10min"' learn cartpole --method nac --policies 2 --minutes 0.2 --json
expect 0 '"vanilla_step": 1' learn cartpole --method vanilla --policies 2 --minutes 0.2 --json
expect 0 'usage: natgrad learn cartpole' learn cartpole --help
expect 2 '--method: required' learn cartpole --policies 2
expect 2 '--method: must be one of nac, vanilla, natural, enac, reinforce, gpomdp; got .sarsa' learn cartpole --method sarsa
expect 2 '--policies: must be in \[1, 100000\], got 0' learn cartpole --method nac --policies 0
expect 2 '--gamma: must lie in \(0, 1\), got 1' learn cartpole --method nac --gamma 1
expect 2 '--minutes: must lie in \(0, 10000\], got -1' learn cartpole --method nac --minutes -1
expect 2 '--noise-scale: must lie in \[0, 1e\+06\], got -1' learn cartpole --method nac --noise-scale -1 --policies 1
expect 2 '--paired: .* needs --method nac, got --method natural' learn cartpole --method natural --paired
expect 0 'true natural gradient at NAC.s update times' learn cartpole --method nac --paired --policies 2 --minutes 0.2
expect 2 '--episodes: needs --method enac, reinforce or gpomdp and a count in \[2, 100000\], got 1 with --method enac' learn cartpole --method enac --episodes 1
expect 2 '--episodes: needs .* got 20 with --method nac' learn cartpole --method nac --episodes 20
expect 2 '--start-state-baseline: .* needs --method enac, got --method reinforce' learn cartpole --method reinforce --start-state-baseline
expect 0 'method enac, gamma 0.99, 2 policies' learn cartpole --method enac --episodes 20 --start-state-baseline --policies 2 --minutes 0.5 --gamma 0.99
expect 0 '"quartiles_minutes_to_1pct": \[' learn cartpole --method natural --policies 2 --minutes 0.2 --json

expect 0 'median trials to low cost \(90% of the improvement\): 60; to converged \(99%\): 150' learn arm --method enac --runs 3
expect 0 '"median_trials_to_low_cost": 60' learn arm --method enac --json
expect 0 '"learned_tracking"' learn arm --method reinforce --trials 60 --json
expect 0 'integral cost' learn arm --method enac --cost integral --trials 30
expect 0 'usage: natgrad learn arm' learn arm --help
expect 2 '--method: must be enac or reinforce, got nac' learn arm --method nac
expect 2 '--target: needs x,y,z \(3 numbers\), got 2' learn arm --method enac --target 0.3,0.2
expect 2 'out of the arm.s reach: the closest hand position inside the joint ranges is 0.8[0-9]* m away' learn arm --method enac --target 1.5,0,0
expect 2 '--cost: must be per-sample or integral, got dt' learn arm --method enac --cost dt
expect 2 '--trials: must be in \[15, 1000000\]' learn arm --method enac --trials 3
expect 2 '--step: must be finite and > 0, got -1' learn arm --method enac --step -1
arm_dir=$(mktemp -d)
expect 0 'method enac' learn arm --method enac --trials 60 --out "$arm_dir/arm.csv"
if ! head -1 "$arm_dir/arm.csv" | grep -q '^method,run,trials,cost$'; then
  echo "FAIL: arm.csv header"; failures=$((failures + 1))
fi
rm -rf "$arm_dir"
expect 2 '/nonexistent.xml: cannot read a CTest JUnit file: File was not found' report --quick --out /nonexistent/r --tests /nonexistent.xml
expect 2 '--out: must name a directory' report --out ''
expect 0 'usage: natgrad report' report --help
expect 2 "--seed: must be an integer in \\[0, 18446744073709551615\\], got '-1'" report --seed -1
expect 2 "--seed: must be an integer in \\[0, 18446744073709551615\\], got '-2'" learn cartpole --method nac --seed -2
expect 2 "--seed: must be an integer in \\[0, 18446744073709551615\\], got '18446744073709551616'" report --seed 18446744073709551616

# The version, and help at every level: `help CMD` is `CMD --help`; a group alone is a usage error.
expect 0 '^natgrad [0-9]+\.[0-9]+\.[0-9]+$' --version
expect 0 'reference mdp +exact references' reference --help
expect 0 'learn arm +eNAC' help learn
expect 0 'usage: natgrad reference lq' help reference lq
expect 0 'usage:.*natgrad check' help check
expect 2 'usage: natgrad reference <command>' reference
expect 2 "unknown command 'foo'" help foo
# --flag=value is --flag value; an integer may be an exact number (1e3), not a fraction.
expect 0 '^J: 48.83064199' reference lq --gamma=0.9 --fields=J
expect 2 "^natgrad: --json: takes no value, got '--json=1'" reference lq --json=1
expect 2 "^natgrad: --max-episodes: must be an integer, got '2.5'" check --estimator gpomdp --horizon 5 --max-episodes 2.5
expect 2 "^natgrad: --max-episodes: must be an integer, got '1e300'" check --estimator gpomdp --horizon 5 --max-episodes=1e300

mdp="$source_dir/docs/examples/two_state_mdp.json"
expect 0 '"J": 13.662867' reference mdp --model "$mdp" --json
# Messages name the rule that is broken: a negative start probability (its sum is 1), a costs
# row of the wrong width (not the transitions); a byte-order mark is read past.
python3 - "$mdp" "/tmp/natgrad_cli_mdp.$$" <<'PY'
import json, sys
model = json.load(open(sys.argv[1]))
json.dump(dict(model, start=[1.5, -0.5]), open(sys.argv[2] + ".start", "w"))
json.dump(dict(model, costs=[[1, 2, 3], [0, 3, 4]]), open(sys.argv[2] + ".costs", "w"))
open(sys.argv[2] + ".bom", "wb").write(b"\xef\xbb\xbf" + open(sys.argv[1], "rb").read())
PY
expect 2 'start\[1\] = -0.5 must be a probability, finite and >= 0' reference mdp --model "/tmp/natgrad_cli_mdp.$$.start"
expect 2 'costs: rows must have A = 2 entries \(one per action\), got 3' reference mdp --model "/tmp/natgrad_cli_mdp.$$.costs"
expect 0 '^J: 13.662867' reference mdp --model "/tmp/natgrad_cli_mdp.$$.bom" --fields J
rm -f /tmp/natgrad_cli_mdp.$$.*
# Terminal states: J of the example (checked against a dense solve on its two other states), and
# a terminal state that is not absorbing refused by name.
terminal="$source_dir/docs/examples/terminal_mdp.json"
expect 0 '^J: 4.772159211' reference mdp --model "$terminal" --fields J
python3 - "$terminal" "/tmp/natgrad_cli_terminal.$$" <<'PY'
import json, sys
json.dump(dict(json.load(open(sys.argv[1])), terminal=[1]), open(sys.argv[2], "w"))
PY
expect 2 'terminal state 1 must be absorbing: transitions\[0\] row 1 needs P\(s\|s, a\) = 1, got 0' reference mdp --model "/tmp/natgrad_cli_terminal.$$"
rm -f /tmp/natgrad_cli_terminal.$$
# A result that overflows double precision (J = 1.35e309) is refused by name, never printed as inf or null.
printf '{"states": 1, "actions": 2, "gamma": 0.9, "transitions": [[0, 0, 0, 1], [0, 1, 0, 1]], "costs": [[1e308, 1.7e308]], "start": [1], "features": [[1], [0]]}' >/tmp/natgrad_cli_big.$$
expect 2 'J: not finite: it overflows double precision' reference mdp --model /tmp/natgrad_cli_big.$$ --json
rm -f /tmp/natgrad_cli_big.$$
# A closed-loop quantity that overflows is named for what it is, not for a solver's internal
# matrix ("C must have finite entries") or as a singular Fisher matrix (pivot -nan).
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); d["mu0"] = [1e200, 0, 0, 0]; json.dump(d, open(sys.argv[2], "w"))' \
  "$source_dir/docs/examples/cartpole.json" /tmp/natgrad_cli_mu.$$
expect 2 "J: the start state's second moment Sigma0 \+ mu0 mu0ᵀ overflows double precision" reference lq --system /tmp/natgrad_cli_mu.$$ --theta 10,15,-90,-25,0
rm -f /tmp/natgrad_cli_mu.$$
expect 2 "natural_gradient: the Fisher matrix's state second moment overflows double precision" reference lq --gamma 1 --horizon 100000 --theta 1,1,1,1,0 --fields natural_gradient
# check: every option's range is stated and enforced; seeds past 2⁶³ are printed as they are.
check=(check --estimator gpomdp --horizon 3 --model "$mdp")
expect 2 '--false-failure-rate: must lie in \[1e-15, 1\), got 1e-200' "${check[@]}" --false-failure-rate 1e-200
expect 2 '--false-pass-rate: must lie in \[1e-15, 1\), got 1e-20' "${check[@]}" --false-pass-rate 1e-20
expect 2 '--max-episodes: must lie in \[1, 1e12\], got 9223372036854775807' "${check[@]}" --max-episodes 9223372036854775807
expect 0 '^ +9223372036854775808$' "${check[@]}" --seed 9223372036854775807 --repetitions 2 --max-episodes 3000 --json
expect 2 '--max-seconds: must be finite and > 0, got -1' "${check[@]}" --max-seconds -1
# A wall-clock budget ends an undecided verdict: exit 4 (inconclusive), the reason naming it.
out=$(timeout 60 "$natgrad" "${check[@]}" --tolerance 0.001 --max-seconds 0.05 2>&1); rc=$?
if [[ $rc -ne 4 || $out != *"the wall-clock budget of 0.05 s ran out"* ]]; then
  echo "FAIL: check --max-seconds 0.05 exited $rc: $out"
  failures=$((failures + 1))
fi
expect 0 '^V: 13.66286704  13.13155323' reference mdp --model "$mdp"
expect 2 '--model: required' reference mdp
expect 2 'theta must have 2 entries, one per feature column, got 3' reference mdp --model "$mdp" --theta 1,2,3

bad=$(mktemp -d)
sed 's/\[1, 1, 0, 1.0\]/[1, 1, 2, 1.0]/' "$mdp" >"$bad/index.json"
expect 2 'index.json: transitions\[5\]\[2\]: must be a whole number in \[0, 2\), got 2' reference mdp --model "$bad/index.json"
sed 's/\[1, 0, 1, 1.0\]/[1, 0, 1, 0.5]/' "$mdp" >"$bad/rows.json"
expect 2 'rows.json: transitions\[0\] row 1 must sum to 1, sums to 0.5' reference mdp --model "$bad/rows.json"
sed 's/"features": \[\[0, 0\], \[1, 0\], \[0, 0\], \[0, 1\]\]/"features": [[1, 0], [0, 1], [1, 0], [0, 1]]/' "$mdp" >"$bad/singular.json"
expect 2 'Fisher matrix is singular' reference mdp --model "$bad/singular.json"
expect 2 '--noise-scale: must lie in \[0, 1e\+06\], got 1e\+308' learn cartpole --method nac --noise-scale 1e308
expect 2 'target \(1e\+308, 0, 0\) m is inf m from the hand.s rest position; the arm reaches less than 1.6 m' learn arm --method enac --target 1e308,0,0
expect 2 '^natgrad: target' learn arm --method enac --target 3,0,0  # refused before Ceres logs anything
expect 0 'reinforce' learn arm --method reinforce --step 1e-320 --runs 1 --trials 15
expect 2 'run 0: 15 trials; final cost inf: diverged, past 1e\+06 times the initial cost; reduce the step 1e\+308' learn arm --method enac --step 1e308 --runs 1 --trials 30
python3 -c "
import json; s = json.load(open('$source_dir/docs/examples/cartpole.json'))
s['Q'] = [[1e6 * x for x in row] for row in s['Q']]; s['R'] = [[1e6 * s['R'][0][0]]]
print(json.dumps(s))" >"$bad/costly.json"
expect 0 'K_opt:$' reference lq --system "$bad/costly.json" --theta 10,15,-90,-25,0
expect 0 '"K_opt": \[\[0.28994' reference lq --system "$bad/costly.json" --theta 10,15,-90,-25,0 --json
expect 2 'Fisher matrix has underflowed .*the policy is deterministic at this theta or no feature varies' reference mdp --model "$mdp" --theta 1e300,-1e300
# A feature constant across the actions: F = 0, yet J and grad J (not asked to divide by F) are
# computed.
printf '{"states": 1, "actions": 2, "gamma": 0.9, "transitions": [[0, 0, 0, 1], [0, 1, 0, 1]], "costs": [[1, 2]], "start": [1], "features": [[1], [1]]}' >/tmp/natgrad_cli_flat.$$
expect 0 '^grad: 0$' reference mdp --model /tmp/natgrad_cli_flat.$$ --fields J,grad
expect 2 'natural_gradient: finite MDP: the Fisher matrix has underflowed' reference mdp --model /tmp/natgrad_cli_flat.$$
rm -f /tmp/natgrad_cli_flat.$$
sed 's/"gamma"/"gama"/' "$mdp" >"$bad/key.json"
expect 2 'key.json: gama: unknown key' reference mdp --model "$bad/key.json"
out_dir=$(mktemp -d)
expect 0 'method natural' learn cartpole --method natural --policies 3 --minutes 0.2 --out "$out_dir/traces.csv"
if ! head -1 "$out_dir/traces.csv" | grep -q '^method,policy,update,samples,minutes,J,K1,K2,K3,K4,eta$'; then
  echo "FAIL: traces.csv header"; failures=$((failures + 1))
fi
if [[ $(ls "$out_dir" | wc -l) -ne 1 ]]; then
  echo "FAIL: a temporary file was left beside traces.csv: $(ls "$out_dir")"; failures=$((failures + 1))
fi
expect 2 'cannot write the output file' learn cartpole --method natural --policies 1 --minutes 0.1 --out /nonexistent/dir/t.csv
rm -rf "$out_dir"
printf '{"A": [[1]]' >"$bad/malformed.json"
expect 2 'malformed.json: malformed JSON at line' reference lq --system "$bad/malformed.json"
sed 's/"gamma": 0.95,//' "$source_dir/docs/examples/cartpole.json" >"$bad/no_gamma.json"
expect 2 'no_gamma.json: gamma: required key is missing' reference lq --system "$bad/no_gamma.json"
sed 's/"R": \[\[0.01\]\]/"R": [[0.01, 0]]/' "$source_dir/docs/examples/cartpole.json" >"$bad/wide_r.json"
expect 2 'wide_r.json: R must be 1x1, got 1x2' reference lq --system "$bad/wide_r.json"
# Hostile files: deep nesting, counts that the data does not back, the wrong document type.
python3 -c "print('[' * 105200 + ']' * 105200)" >"$bad/deep.json"
expect 2 'deep.json: malformed JSON: nested deeper than 32 levels' reference lq --system "$bad/deep.json"
expect 2 'deep.json: malformed JSON: nested deeper than 32 levels' reference mdp --model "$bad/deep.json"
printf '[1, 2]' >"$bad/array.json"
expect 2 'array.json: the document: must be a JSON object, got an array' reference mdp --model "$bad/array.json"
printf '{"states": 2, "actions": 99999999, "gamma": 0.9, "transitions": [], "costs": [[1, 2], [0, 3]], "start": [1, 0], "features": [[0]]}' >"$bad/huge.json"
expect 2 'huge.json: features: must have 199999998 rows \(S·A, one per state-action pair\), got 1' reference mdp --model "$bad/huge.json"
python3 -c "print('<a>' * 200000 + '</a>' * 200000)" >"$bad/deep.xml"
expect 2 'deep.xml: not a CTest JUnit file: no <testsuite> element' report --quick --out "$bad/r" --tests "$bad/deep.xml"
expect 2 "$bad: cannot read a CTest JUnit file: it is a directory" report --quick --out "$bad/r" --tests "$bad"
printf '<testsuite><testcase' >"$bad/broken.xml"
expect 2 'broken.xml: cannot read a CTest JUnit file' report --quick --out "$bad/r" --statistical-tests "$bad/broken.xml"
rm -rf "$bad" /tmp/natgrad_cli_err.$$

echo "cli: $failures failed"
[[ $failures -eq 0 ]]

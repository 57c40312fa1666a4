#!/usr/bin/env bash
# The CLI's contract: valid runs exit 0 with the documented keys; bad input exits 2 with a
# message naming the value and the rule, and prints nothing on stdout.
set -u
natgrad=$1
source_dir=$2
failures=0

expect() {  # expect CODE PATTERN ARGS...: exit code CODE, stderr+stdout matching PATTERN
  local code=$1 pattern=$2
  shift 2
  local out err rc
  out=$("$natgrad" "$@" 2>/tmp/natgrad_cli_err.$$); rc=$?
  err=$(cat /tmp/natgrad_cli_err.$$)
  if [[ $rc -ne $code ]]; then
    echo "FAIL: natgrad $* exited $rc, expected $code; stderr: $err"; failures=$((failures + 1))
  elif ! grep -qE -- "$pattern" <<<"$out$err"; then
    echo "FAIL: natgrad $* output does not match /$pattern/: $out$err"; failures=$((failures + 1))
  elif [[ $code -ne 0 && -n "$out" ]]; then
    echo "FAIL: natgrad $* wrote to stdout on error: $out"; failures=$((failures + 1))
  fi
}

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
expect 2 'cannot open the system file' reference lq --system /nonexistent.json
expect 2 'unknown command' frobnicate

bad=$(mktemp -d)
printf '{"A": [[1]]' >"$bad/malformed.json"
expect 2 'malformed.json: malformed JSON at line' reference lq --system "$bad/malformed.json"
sed 's/"gamma": 0.95,//' "$source_dir/docs/examples/cartpole.json" >"$bad/no_gamma.json"
expect 2 'no_gamma.json: gamma: required key is missing' reference lq --system "$bad/no_gamma.json"
sed 's/"R": \[\[0.01\]\]/"R": [[0.01, 0]]/' "$source_dir/docs/examples/cartpole.json" >"$bad/wide_r.json"
expect 2 'wide_r.json: R must be 1x1, got 1x2' reference lq --system "$bad/wide_r.json"
rm -rf "$bad" /tmp/natgrad_cli_err.$$

echo "cli: $failures failed"
[[ $failures -eq 0 ]]

#!/usr/bin/env bash
# Where the natgrad programs write, and what happens when they cannot. `--out` keeps what the
# path is: a regular file its permissions, and a FIFO, a terminal or a device (or a link to one)
# is written in place (its reader gets the data; /dev/null stays a device); a directory is
# refused by name. A write that fails (/dev/full: "No space left on device") exits 2 naming the
# output, on standard output as in a file, for natgrad and natgrad-selftest alike. A report
# over another user's is refused by name, the old one kept.
#   output_paths_test.sh NATGRAD NATGRAD_SELFTEST SOURCE_DIR
set -u
natgrad=$1
selftest=$2
source_dir=$3
failures=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

learn=(learn cartpole --method natural --policies 2 --minutes 0.2)
header='^method,policy,update,'  # the first line of learn cartpole's CSV

# A regular file keeps its mode.
printf 'old\n' >"$work/private.csv"
chmod 600 "$work/private.csv"
"$natgrad" "${learn[@]}" --out "$work/private.csv" >/dev/null || fail "--out a 0600 file exited $?"
[[ $(stat -c %a "$work/private.csv") == 600 ]] ||
  fail "--out a 0600 file left mode $(stat -c %a "$work/private.csv")"
grep -qE "$header" "$work/private.csv" || fail "--out a 0600 file: not the CSV"

# (A symlink to a regular file is replaced, never written through: interrupt_test.sh.)

# A FIFO's reader gets the CSV, and the FIFO stays (a reader that no writer opens gives up).
mkfifo "$work/pipe"
timeout 60 cat "$work/pipe" >"$work/from_pipe" &
reader=$!
"$natgrad" "${learn[@]}" --out "$work/pipe" >/dev/null || fail "--out a FIFO exited $?"
wait "$reader"
[[ -p "$work/pipe" ]] || fail "--out a FIFO replaced it"
grep -qE "$header" "$work/from_pipe" || fail "--out a FIFO: the reader got $(wc -c <"$work/from_pipe") bytes"

# /proc/self/fd/1 (here a pipe to grep) and a device, written in place.
"$natgrad" "${learn[@]}" --out /proc/self/fd/1 | grep -qE "$header" ||
  fail "--out /proc/self/fd/1: the pipe's reader did not get the CSV"
"$natgrad" "${learn[@]}" --out /dev/null >/dev/null || fail "--out /dev/null exited $?"
[[ -c /dev/null ]] || fail "--out /dev/null is no longer a character device"
ln -s /dev/null "$work/to_null"
"$natgrad" "${learn[@]}" --out "$work/to_null" >/dev/null || fail "--out a link to /dev/null exited $?"
[[ -L "$work/to_null" && -c /dev/null ]] || fail "--out a link to /dev/null replaced the link"

# Refusals, by name and exit code 2, with nothing written.
source "$(dirname "${BASH_SOURCE[0]}")/outcome.sh"
expect_refusal() {  # expect_refusal PATTERN COMMAND...: exit 2, stderr matching PATTERN
  local pattern=$1
  shift
  local err rc outcome
  err=$(timeout 120 "$@" 2>&1 >/dev/full); rc=$?
  outcome=$(classify_outcome 2 "$rc" "$pattern" "" "$err")
  record "write errors" "$outcome"
  [[ $outcome == clean ]] || fail "$* ($outcome): exited $rc, expected 2 and /$pattern/: $err"
}
mkdir "$work/dir"
expect_refusal "$work/dir: cannot write the output file: is a directory" \
  "$natgrad" "${learn[@]}" --out "$work/dir"
expect_refusal '/dev/full: cannot write the output file: No space left on device' \
  "$natgrad" "${learn[@]}" --out /dev/full
expect_refusal '/dev/full: cannot write the output file: No space left on device' \
  "$natgrad" learn arm --method enac --trials 20 --out /dev/full

# Standard output that cannot take the result (stdout is /dev/full in expect_refusal).
full='standard output: cannot write: No space left on device'
expect_refusal "natgrad: $full" "$natgrad" reference lq --json
expect_refusal "natgrad: $full" "$natgrad" reference lq
expect_refusal "natgrad: $full" "$natgrad" --help
expect_refusal "natgrad: $full" "$natgrad" reference mdp --model "$source_dir/docs/examples/two_state_mdp.json"
expect_refusal "natgrad: $full" "$natgrad" check --estimator gpomdp --horizon 3 \
  --model "$source_dir/docs/examples/two_state_mdp.json" --max-episodes 4000 --json
expect_refusal "natgrad-selftest: $full" "$selftest" --family mdp-finite --cases 2

# Another user's report, for a run as nobody (when the test runs as root and nobody can reach
# the program): a directory it cannot read is refused at once; one it can read but not replace
# is kept, after the new report was computed, with no staging directory left; both exit 2.
as_nobody=(setpriv --reuid=nobody --regid=nogroup --clear-groups)
if [[ $(id -u) -eq 0 ]] && command -v setpriv >/dev/null && "${as_nobody[@]}" test -x "$natgrad"; then
  shared=$(mktemp -d -p "$work")
  chmod 1777 "$work" "$shared"
  mkdir "$shared/report"
  printf 'natgrad report; the files it wrote:\nindex.html\n' >"$shared/report/.natgrad-report"
  printf '<html>the old report</html>\n' >"$shared/report/index.html"
  for mode in 700 555; do
    chmod "$mode" "$shared/report"
    "${as_nobody[@]}" "$natgrad" report --quick --out "$shared/report" >/dev/null 2>"$work/err"
    rc=$?
    reason=$([[ $mode == 700 ]] && echo "cannot be examined" || echo "cannot put the new report in place")
    [[ $rc -eq 2 ]] && grep -q "$reason" "$work/err" || fail "another user's report, mode $mode: exit $rc, $(tail -c 300 "$work/err")"
    grep -q "the old report" "$shared/report/index.html" || fail "another user's report, mode $mode: not kept"
    [[ -z $(find "$shared" -maxdepth 1 -name '.report.staging-*') ]] || fail "mode $mode left a staging directory"
  done
  chmod 755 "$shared/report"
else
  echo "skipped: another user's report (needs root, setpriv, and a program that nobody can run)"
fi

echo "output paths: $failures failed"
[[ $failures -eq 0 ]]

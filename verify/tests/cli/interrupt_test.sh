#!/usr/bin/env bash
# Outputs are never lost: natgrad report replaces only a report (marker file) and does so in
# one step; SIGINT, SIGTERM, SIGQUIT, SIGUSR1 or SIGPIPE at any moment of a run ends it within
# a second with 128 + N, the old report unchanged, no temporary left and no gnuplot still
# running (also when gnuplot hangs); a run killed by SIGKILL leaves a staging directory that the next run removes;
# the CSV writer never follows a planted symlink.
set -u
set -m  # job control: background runs get SIGINT delivered, not ignored
natgrad=$1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# gnuplot through a wrapper that records each child's PID, so survivors can be found;
# NATGRAD_TEST_HANG makes it hang like a deadlocked gnuplot.
cat >gnuplot-wrapper <<'WRAP'
#!/usr/bin/env bash
echo $$ >>"$NATGRAD_TEST_PIDS"
if [[ -n "${NATGRAD_TEST_HANG:-}" && "$1" != --version ]]; then
  echo $$ >>"$NATGRAD_TEST_PIDS.drawing"
  exec sleep 1000
fi
exec gnuplot "$@"
WRAP
chmod +x gnuplot-wrapper
export NATGRAD_GNUPLOT="$work/gnuplot-wrapper" NATGRAD_TEST_PIDS="$work/pids"

"$natgrad" report --quick --out r >/dev/null 2>&1 || fail "the first report did not succeed"
before=$(md5sum <r/index.html)

leftovers() { ls -A | grep -E '^\.r\.|interrupted' ; }
survivors() { while read -r pid; do kill -0 "$pid" 2>/dev/null && echo "$pid"; done <pids; }

interrupt() {  # interrupt SIGNAL DELAY|drawing: after DELAY seconds, or once gnuplot draws
  : >pids
  : >pids.drawing
  "$natgrad" report --quick --out r >/dev/null 2>err &
  local pid=$! start end rc
  if [[ $2 == drawing ]]; then
    for _ in $(seq 600); do [[ -s pids.drawing ]] && break; sleep 0.1; done
  else
    sleep "$2"
  fi
  start=$(date +%s%N)
  kill -"$1" "$pid" 2>/dev/null
  wait "$pid"; rc=$?
  end=$(date +%s%N)
  if [[ $rc -eq 0 ]]; then return; fi  # finished before the signal: nothing to check
  interrupted=$((interrupted + 1))
  local expected=$((128 + $(kill -l "$1")))
  [[ $rc -eq $expected ]] || fail "$1 after $2 s: exit $rc, expected $expected: $(cat err)"
  (( (end - start) / 1000000 < 1000 )) || fail "$1 after $2 s: took $(( (end - start) / 1000000 )) ms"
  [[ $(md5sum <r/index.html) == "$before" ]] || fail "$1 after $2 s: the old report changed"
  [[ -z $(leftovers) ]] || fail "$1 after $2 s: left $(leftovers)"
  sleep 0.1
  [[ -z $(survivors) ]] || fail "$1 after $2 s: gnuplot still running: $(survivors)"
}
interrupted=0
for delay in 0.05 0.2 0.4 0.5 0.6 0.7 0.8 0.9; do interrupt INT "$delay"; done
for delay in 0.3 0.75; do interrupt TERM "$delay"; done
for signal in QUIT USR1 PIPE; do interrupt "$signal" 0.5; done
NATGRAD_TEST_HANG=1 interrupt INT drawing
[[ -s pids.drawing ]] || fail "the hanging gnuplot was never started"
[[ $interrupted -ge 12 ]] || fail "only $interrupted of 14 runs were still running at their signal"

# A closed pipe's reader: the report's one line meets SIGPIPE, and nothing is left.
"$natgrad" report --quick --out r 2>/dev/null | head -c 0
[[ -z $(leftovers) ]] || fail "report | head -c 0 left $(leftovers)"

# SIGKILL: the staging directory stays, and the next run removes it.
"$natgrad" report --quick --out r >/dev/null 2>&1 &
sleep 0.4; kill -KILL $! 2>/dev/null; wait $! 2>/dev/null
[[ $(md5sum <r/index.html) == "$before" ]] || fail "SIGKILL: the old report changed"
"$natgrad" report --quick --out r >/dev/null 2>&1 || fail "the run after SIGKILL failed"
[[ -z $(leftovers) ]] || fail "the run after SIGKILL left $(leftovers)"

# --out never replaces what is not a report.
echo "my notes" >notes.txt
"$natgrad" report --quick --out notes.txt >/dev/null 2>err; rc=$?
[[ $rc -eq 2 && $(cat notes.txt) == "my notes" ]] || fail "--out FILE: exit $rc, file now '$(cat notes.txt)'"
grep -q 'notes.txt: exists and is not a directory' err || fail "--out FILE message: $(cat err)"
mkdir thesis && echo "chapter 1" >thesis/ch1.txt
"$natgrad" report --quick --out thesis >/dev/null 2>err; rc=$?
[[ $rc -eq 2 && -f thesis/ch1.txt ]] || fail "--out DIR with a user's file: exit $rc"
grep -q 'thesis: exists and is not a natgrad report' err || fail "--out DIR message: $(cat err)"
mkdir empty
"$natgrad" report --quick --out empty >/dev/null 2>&1 && [[ -f empty/index.html ]] ||
  fail "--out an empty directory was refused"

# The CSV writer replaces a symlink at its path instead of writing through it.
echo "precious" >victim
ln -s victim traces.csv
"$natgrad" learn cartpole --method natural --policies 1 --minutes 0.05 --out traces.csv \
  >/dev/null 2>err || fail "learn --out: $(cat err)"
[[ $(cat victim) == "precious" && -f traces.csv && ! -L traces.csv ]] ||
  fail "learn --out followed a symlink"
[[ -z $(ls -A | grep '^\.traces') ]] || fail "learn --out left $(ls -A | grep '^\.traces')"

echo "interrupt: $failures failed"
[[ $failures -eq 0 ]]

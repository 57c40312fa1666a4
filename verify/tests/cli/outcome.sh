# The outcome of one hostile-input case, as the audit counts it (scripts/hostile_input_audit.sh)
# and the CLI tests check it. Sourced by cli_test.sh and output_paths_test.sh.
#   classify_outcome EXPECTED_CODE RC PATTERN STDOUT STDERR
# prints one of: hang (killed by the 120 s timeout), crash (a signal, a sanitizer's report),
# wrong-exit, garbage (a non-finite number printed with exit 0, or stdout written on an error),
# misleading (the right exit code without the message that names the value and the rule),
# clean.
classify_outcome() {
  local code=$1 rc=$2 pattern=$3 out=$4 err=$5
  if ((rc == 124)); then
    echo hang
  elif ((rc > 128 && rc != code)) || grep -qE 'AddressSanitizer|UndefinedBehaviorSanitizer|runtime error:' <<<"$err"; then
    echo crash
  elif ((rc != code)); then
    echo wrong-exit
  elif ((code == 0)) && grep -qiE '(^|[^a-z_])-?(nan|inf)([^a-z_]|$)' <<<"$out"; then
    echo garbage
  elif ((code != 0)) && [[ -n $out ]]; then
    echo garbage
  elif ! grep -qE -- "$pattern" <<<"$out$err"; then
    echo misleading
  else
    echo clean
  fi
}

# record SURFACE OUTCOME: one line for the audit, when NATGRAD_AUDIT_LOG names its file.
record() {
  [[ -n ${NATGRAD_AUDIT_LOG:-} ]] && printf '%s\t%s\n' "$1" "$2" >>"$NATGRAD_AUDIT_LOG"
  return 0
}

# The surface of a natgrad command line: its command words, up to the first option.
surface_of() {
  local words=()
  for word in "$@"; do
    [[ $word == -* || ${#words[@]} -ge 2 ]] && break
    words+=("$word")
  done
  echo "natgrad ${words[*]:-(no command)}"
}

#!/bin/sh
# Runs the bad-input corpus: every case under tests/bad-input/<tool>/<name>/ (see README.md).
#
#   run.sh                 all cases
#   run.sh dmp-fit         the cases of one tool
#   run.sh dmp-fit/nan ... the named cases (paths relative to this directory, or absolute)
#
# The tools are taken from PATH; DMPTK_BIN, when set, is put first on PATH.
# Prints `ok CASE` or `FAIL CASE: reason` per case and ends with `N passed, M failed`;
# exits 1 when a case failed (or none ran).

LC_ALL=C
export LC_ALL
here=$(cd "$(dirname "$0")" && pwd)
# The source tree, for cases that source a helper (tests/support/wait.sh).
: "${DMPTK_SOURCE:=$(cd "$here/../.." && pwd)}"
export DMPTK_SOURCE
[ -n "${DMPTK_BIN:-}" ] && PATH="$DMPTK_BIN:$PATH" && export PATH
# Sanitizer reports must be visible as a distinct exit status (the ctest environment
# sets the same; these are for running the script by hand).
: "${ASAN_OPTIONS:=detect_leaks=1:exitcode=99}"
: "${UBSAN_OPTIONS:=print_stacktrace=1:halt_on_error=1:exitcode=98}"
export ASAN_OPTIONS UBSAN_OPTIONS
limit=${DMPTK_CASE_TIMEOUT:-60}

# What the runner leaves in `out` before every run; it must be there, unchanged, after.
sentinel='sentinel: left by the bad-input runner; a failed run must not touch this file'

if command -v timeout >/dev/null 2>&1; then
  with_timeout() { timeout "$limit" "$@"; }
else
  with_timeout() { "$@"; }
fi

scratch=$(mktemp -d "${TMPDIR:-/tmp}/dmptk-bad-input.XXXXXX") || exit 1
trap 'rm -rf "$scratch"' EXIT
trap 'exit 130' INT TERM
work=$scratch/work
printf '%s\n' "$sentinel" >"$scratch/sentinel"

passed=0
failed=0

# Collect the case directories named by the arguments (a case dir holds `cmd`).
cases=$scratch/cases
: >"$cases"
[ $# -eq 0 ] && set -- "$here"
for arg in "$@"; do
  case $arg in
    /*) dir=$arg ;;
    *) if [ -d "$arg" ] && [ ! -d "$here/$arg" ]; then dir=$(cd "$arg" && pwd); else dir=$here/$arg; fi ;;
  esac
  if [ ! -d "$dir" ]; then
    printf '%s\n' "FAIL $arg: no such case or directory"
    failed=$((failed + 1))
    continue
  fi
  find "$dir" -type f -name cmd | sed 's|/cmd$||' | sort >>"$cases"
done

# run_once COMMAND: runs COMMAND in a fresh $work holding the case's files and `out`;
# sets $rc and leaves $scratch/stdout, $scratch/stderr, $scratch/before, $scratch/after
run_once() {
  rm -rf "$work"
  mkdir -p "$work"
  # Files that all the cases of a tool share (<tool>/shared/), then the case's own.
  if [ -d "$(dirname "$casedir")/shared" ]; then cp -R "$(dirname "$casedir")/shared/." "$work/"; fi
  cp -R "$casedir/." "$work/"
  rm -f "$work/cmd" "$work/expect" "$work/note"
  cp "$scratch/sentinel" "$work/out"
  (cd "$work" && ls -A) >"$scratch/before"
  if [ -f "$work/input" ]; then stdin=$work/input; else stdin=/dev/null; fi
  (cd "$work" && with_timeout sh -c "$1" <"$stdin" >"$scratch/stdout" 2>"$scratch/stderr")
  rc=$?
  (cd "$work" && ls -A) >"$scratch/after"
}

# shown TEXT: for the report, control bytes as '?', at most 300 characters
shown() { printf '%s\n' "$1" | cut -c1-300 | tr -c '[:print:]\n' '?'; }

# check WHAT: prints nothing and returns 0, or prints the reason and returns 1
check() {
  what=$1
  if [ "$rc" -eq 124 ] && [ "$limit" -gt 0 ] && command -v timeout >/dev/null 2>&1; then
    printf '%s\n' "$what: timed out after ${limit}s"; return 1
  fi
  first=$(head -n 1 "$scratch/stderr")
  set -- $(wc -lc <"$scratch/stderr")
  lines=$1 bytes=$2
  case $rc in
    99) printf '%s\n' "$what: AddressSanitizer/LeakSanitizer report (exit 99): $(shown "$first")"; return 1 ;;
    98) printf '%s\n' "$what: UndefinedBehaviorSanitizer report (exit 98): $(shown "$first")"; return 1 ;;
  esac
  if [ "$rc" -ge 128 ]; then printf '%s\n' "$what: killed by signal $((rc - 128)): $(shown "$first")"; return 1; fi
  if [ "$rc" -ne "$want_rc" ]; then
    printf '%s\n' "$what: exit $rc, expected $want_rc; stderr: $(shown "${first:-(empty)}")"; return 1
  fi
  if [ "$bytes" -eq 0 ]; then printf '%s\n' "$what: nothing on stderr"; return 1; fi
  # exactly one line, newline-terminated, and no NUL (which the shell would drop from $first)
  if [ "$lines" -ne 1 ] || [ "$bytes" -ne $((${#first} + 1)) ]; then
    if [ "$(tr -d '\000' <"$scratch/stderr" | wc -c)" -ne "$bytes" ]; then
      printf '%s\n' "$what: NUL byte on stderr: $(shown "$first")"
    else
      printf '%s\n' "$what: stderr is not exactly one line ($lines newlines): $(tr '\n' '|' <"$scratch/stderr" | cut -c1-300 | tr -c '[:print:]\n' '?')"
    fi
    return 1
  fi
  case $first in
    "$tool: "*) ;;
    *) printf '%s\n' "$what: stderr does not start with '$tool: ': $(shown "$first")"; return 1 ;;
  esac
  if ! printf '%s\n' "$first" | grep -Eq -e "$want_re"; then
    printf '%s\n' "$what: stderr does not match /$want_re/: $(shown "$first")"; return 1
  fi
  if ! cmp -s "$scratch/sentinel" "$work/out"; then
    if [ -f "$work/out" ]; then printf '%s\n' "$what: the existing file 'out' was changed"; else printf '%s\n' "$what: the existing file 'out' was removed"; fi
    return 1
  fi
  if ! cmp -s "$scratch/before" "$scratch/after"; then
    printf '%s\n' "$what: left files behind: $(comm -13 "$scratch/before" "$scratch/after" | tr '\n' ' ')"; return 1
  fi
  return 0
}

while IFS= read -r casedir; do
  [ -n "$casedir" ] || continue
  case $casedir in
    "$here"/*) name=${casedir#"$here"/} ;;
    *) name=$casedir ;;
  esac
  tool=$(basename "$(dirname "$casedir")")   # cases are <tool>/<name>/
  reason=
  if [ ! -f "$casedir/expect" ]; then
    reason="no expect file"
  else
    want_rc=$(sed -n 1p "$casedir/expect")
    want_re=$(sed -n 2p "$casedir/expect")
    case $want_rc in
      1 | 2) ;;
      *) reason="expect: first line must be 1 or 2, not '$want_rc'" ;;
    esac
    [ -z "$reason" ] && [ -z "$want_re" ] && reason="expect: second line (the regex) is empty"
  fi
  if [ -z "$reason" ]; then
    cmd=$(cat "$casedir/cmd")
    run_once "$cmd"
    reason=$(check "run")
    # A data error must leave an existing output file alone: run it again writing to `out`
    # (unless the command already names an output itself).
    if [ -z "$reason" ] && [ "$want_rc" -eq 1 ] && ! printf '%s\n' "$cmd" | grep -Eq -e '(^|[[:space:]])(-o|--output)([[:space:]=]|$)'; then
      run_once "$cmd -o out"
      reason=$(check "with -o out")
      if [ -z "$reason" ] && [ -s "$scratch/stdout" ]; then
        reason="with -o out: $(wc -c <"$scratch/stdout" | tr -d ' ') bytes on stdout"
      fi
    fi
  fi
  if [ -z "$reason" ]; then
    printf '%s\n' "ok   $name"
    passed=$((passed + 1))
  else
    printf '%s\n' "FAIL $name: $reason"
    [ -f "$casedir/note" ] && sed 's/^/       note: /' "$casedir/note"
    failed=$((failed + 1))
  fi
done <"$cases"

printf '%s\n' "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]

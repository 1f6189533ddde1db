#!/bin/sh
# Golden CLI cases: tests/cases/<tool>/<NNNN>/ holds
#   cmd         a sh command line, run in a scratch copy of the case directory;
#               $DATA is the shipped data/ directory, the built tools are on PATH
#   input       optional standard input
#   expout      expected standard output; numbers compared by table-diff within
#               the tolerance in `tolerance` ("REL ABS", default "1e-9 1e-12")
#   experr      optional expected standard error (exact)
#   should-fail optional expected exit status (default 0)
# Usage: run.sh [CASE_DIR...]; UPDATE=1 rewrites expout/experr from the actual
# output, for review with git diff before committing.
set -u
here=$(cd "$(dirname "$0")" && pwd)
src=${DMPTK_SOURCE:-$(cd "$here/../.." && pwd)}
DATA=$src/data
export DATA
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
if [ $# -eq 0 ]; then set -- "$here"/*/[0-9]*; fi
passed=0
failed=0
for case in "$@"; do
  [ -f "$case/cmd" ] || continue
  name=${case#"$here"/}
  work=$scratch/work
  rm -rf "$work"
  cp -R "$case" "$work"
  want_status=0
  [ -f "$case/should-fail" ] && want_status=$(cat "$case/should-fail")
  stdin=/dev/null
  [ -f "$case/input" ] && stdin=$work/input
  (cd "$work" && sh ./cmd <"$stdin" >"$scratch/out" 2>"$scratch/err")
  status=$?
  if [ "${UPDATE:-0}" = 1 ]; then
    cp "$scratch/out" "$case/expout"
    if [ -s "$scratch/err" ] || [ -f "$case/experr" ]; then cp "$scratch/err" "$case/experr"; fi
  fi
  why=""
  if [ "$status" -ne "$want_status" ]; then
    why="exit status $status, expected $want_status"
  elif ! table-diff "$case/expout" "$scratch/out" $( [ -f "$case/tolerance" ] && sed 's/^\([^ ]*\) \([^ ]*\)$/--rel \1 --abs \2/' "$case/tolerance") 2>"$scratch/diff"; then
    why="stdout: $(cat "$scratch/diff")"
  elif [ -f "$case/experr" ] && ! cmp -s "$case/experr" "$scratch/err"; then
    why="stderr differs: $(head -c 400 "$scratch/err")"
  elif [ ! -f "$case/experr" ] && [ -s "$scratch/err" ]; then
    why="unexpected stderr: $(head -c 400 "$scratch/err")"
  fi
  if [ -z "$why" ]; then
    passed=$((passed + 1))
    echo "ok   $name"
  else
    failed=$((failed + 1))
    echo "FAIL $name: $why"
  fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

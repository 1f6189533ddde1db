#!/bin/sh
# Golden CLI cases: tests/cases/<tool>/<NNNN>/ holds
#   cmd         a sh command line, run in a scratch copy of the case directory;
#               $DATA is the shipped data/ directory, the built tools are on PATH
#   input       optional standard input
#   expout      expected standard output; numbers compared by table-diff within
#               the tolerance in `tolerance` ("REL ABS", default "1e-9 1e-12")
#   experr      optional expected standard error (exact)
#   should-fail optional expected exit status (default 0)
# and where the expected output comes from, one of (a case with neither fails):
#   expected.sh computes expout independently of the tools (a closed form, in
#               awk): `sh expected.sh > expout`. The runner runs it in an empty
#               directory with no dmptk tool on PATH and fails the case when its
#               output and expout differ (table-diff, the case's tolerance), so
#               an expout recorded from the tool cannot pass as independent.
#   note        one or two sentences: the invariant the case checks instead of an
#               independent expout (an error message and exit status, byte-identical
#               output for the same seed, a round trip, a law recomputed by the cmd
#               itself from the tool's log, ...), and what of expout is recorded
#               from the tool, if anything.
# Usage: run.sh [CASE_DIR...]; UPDATE=1 rewrites expout/experr for review with
# git diff before committing: expout from expected.sh where there is one (never
# from the tool: a tool that disagrees with it still fails), else from the
# tool's output; experr from the tool's standard error.
set -u
here=$(cd "$(dirname "$0")" && pwd)
src=${DMPTK_SOURCE:-$(cd "$here/../.." && pwd)}
DATA=$src/data
export DATA
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
if [ $# -eq 0 ]; then set -- "$here"/*/[0-9]*; fi

# PATH without the directories that hold a dmptk tool (or the test helpers), for expected.sh.
tools="dmp-fit dmp-run dmp-db dmp-generalize throw-sim track-ball cup-sim manifold-learn power-learn table-diff traj-compare"
independent_path=
rest=$PATH:
while [ -n "$rest" ]; do
  dir=${rest%%:*}
  rest=${rest#*:}
  [ -n "$dir" ] || continue
  keep=1
  for t in $tools; do
    if [ -x "$dir/$t" ]; then keep=0; break; fi
  done
  [ "$keep" = 1 ] && independent_path=${independent_path:+$independent_path:}$dir
done

# compare EXPECTED ACTUAL: table-diff within the case's tolerance; the difference in $scratch/diff
compare() {
  table-diff "$1" "$2" $( [ -f "$case/tolerance" ] && sed 's/^\([^ ]*\) \([^ ]*\)$/--rel \1 --abs \2/' "$case/tolerance") 2>"$scratch/diff"
}

passed=0
failed=0
for case in "$@"; do
  [ -f "$case/cmd" ] || continue
  case=$(cd "$case" && pwd)
  name=${case#"$here"/}
  why=""
  # The provenance of expout: expected.sh's own output, or a note.
  if [ -f "$case/expected.sh" ]; then
    rm -rf "$scratch/indep"
    mkdir "$scratch/indep"
    (cd "$scratch/indep" && PATH=$independent_path sh "$case/expected.sh" </dev/null >"$scratch/expected" 2>"$scratch/expected.err")
    indep_status=$?
    if [ "$indep_status" -ne 0 ] || [ -s "$scratch/expected.err" ]; then
      why="expected.sh failed (status $indep_status, no dmptk tool on PATH): $(head -c 400 "$scratch/expected.err")"
    elif [ "${UPDATE:-0}" = 1 ]; then
      cp "$scratch/expected" "$case/expout"
    elif ! compare "$case/expout" "$scratch/expected"; then
      why="expout is not what expected.sh computes: $(cat "$scratch/diff")"
    fi
  elif [ ! -s "$case/note" ]; then
    why="neither expected.sh nor note: say where expout comes from (see the header of run.sh)"
  fi
  work=$scratch/work
  rm -rf "$work"
  cp -R "$case" "$work"
  rm -f "$work/note"
  want_status=0
  [ -f "$case/should-fail" ] && want_status=$(cat "$case/should-fail")
  stdin=/dev/null
  [ -f "$case/input" ] && stdin=$work/input
  (cd "$work" && sh ./cmd <"$stdin" >"$scratch/out" 2>"$scratch/err")
  status=$?
  if [ "${UPDATE:-0}" = 1 ]; then
    [ -f "$case/expected.sh" ] || cp "$scratch/out" "$case/expout"
    if [ -s "$scratch/err" ] || [ -f "$case/experr" ]; then cp "$scratch/err" "$case/experr"; fi
  fi
  if [ -n "$why" ]; then
    :
  elif [ "$status" -ne "$want_status" ]; then
    why="exit status $status, expected $want_status"
  elif ! compare "$case/expout" "$scratch/out"; then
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
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]

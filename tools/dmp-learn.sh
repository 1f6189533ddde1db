#!/bin/sh
# dmp-learn: the whole method of Nemec, Vuga and Ude in one run, stages
# 1 -> 2 -> 3 -> 5, as a script over the tools (dmp-generalize,
# manifold-learn, power-learn, dmp-run, dmp-db); see dmp-learn(1).
# Configured by CMake into the build's bin/ (the version below), installed
# beside the tools it calls, which it takes from its own directory first.
set -u
version='@PROJECT_VERSION@'
me=dmp-learn
here=$(cd "$(dirname "$0")" && pwd)
PATH=$here:$PATH
export PATH

usage() {
  cat <<'EOF'
Usage: dmp-learn --db DIR --target C=V[,C=V...] --env CMD [OPTIONS]
The paper's method in one run: stage 1 generalizes the examples of DIR to
the query of the target (dmp-generalize); stage 2 learns on their manifold
(manifold-learn) until the goal is met or the manifold stops improving;
only then stage 3 learns all the movement's parameters (power-learn), from
stage 2's best; stage 5 adds the learned movement to DIR (dmp-db add).
Writes the learned dmp row.

  -d, --db DIR             the example database (see dmp-db(1))
  -t, --target C=V[,...]   target values of outcome columns, e.g. x=2.5,y=0.25
      --weights C=W[,...]  weights of the target's columns in the error
  -e, --env CMD            the environment, a shell command each stage starts
      --precision E        the goal: an error of at most E (default 0.01)
      --tolerance C[+C...]=T[,...]  the goal instead: every group of target
                           columns within T of the target (Euclidean)
      --query V[,V...]     stage 1's query (default: the target's values of the
                           database's query names); the new example's is what
                           the result was measured to reach (or this query, when
                           the outcome does not measure the query's names)
  -m, --method M           stage 2's method: secant (default), const or fd
      --stall N            stage 2 ends when its best error has fallen by less
                           than 1 % over the last N roll-outs (default 10)
      --manifold-rollouts N  stage 2's budget (default 100)
      --power-rollouts N   stage 3's budget (default 1000)
      --generalization 'OPTS'  more options of stages 1 and 2 alike (the
                           generalization and model options of dmp-generalize
                           and manifold-learn)
      --stage2 'OPTS'      more options of manifold-learn
      --stage3 'OPTS'      more options of power-learn
      --no-add             stop after learning: no stage 5
      --keep DIR           also write each stage's movement into DIR
                           (stage1.dmp, stage2.dmp and, if it ran, stage3.dmp)
      --log FILE           log every roll-out of stages 2 and 3 in FILE, one
                           section per stage (never overwrites FILE)
      --resume FILE        continue the run logged in FILE, with the same options
  -o, --output FILE        write the learned dmp row to FILE (atomically)
  -q, --quiet              no stage summaries on standard error
  -h, --help               show this help and exit
  -V, --version            show the version and exit

See dmp-learn(1).
EOF
}

die() { # die STATUS MESSAGE: one line on stderr
  printf '%s: %s\n' "$me" "$2" >&2
  exit "$1"
}
need() { [ $# -ge 2 ] || die 2 "option '$1' needs a value"; }
whole() { # whole OPTION VALUE: a whole number from 1 to 1000000000
  case $2 in '' | *[!0-9]* | 0*) die 2 "$1 must be a whole number from 1 to 1000000000, not $2" ;; esac
  if [ "${#2}" -gt 10 ] || [ "$2" -gt 1000000000 ]; then
    die 2 "$1 must be a whole number from 1 to 1000000000, not $2"
  fi
}

db='' target='' weights='' env='' precision='' tolerance='' query='' method=secant stall=10
manifold_rollouts=100 power_rollouts=1000 gen_opts='' stage2_opts='' stage3_opts=''
add=1 log='' resume='' output=- quiet=0 env_given=0 keep=''
while [ $# -gt 0 ]; do
  opt=$1
  case $opt in
    --*=*) val=${opt#*=}; opt=${opt%%=*}; shift; set -- "$opt" "$val" "$@" ;;
  esac
  case $1 in
    -d | --db) need "$@"; db=$2; shift 2 ;;
    -t | --target) need "$@"; target=$2; shift 2 ;;
    --weights) need "$@"; weights=$2; shift 2 ;;
    -e | --env) need "$@"; env=$2; env_given=1; shift 2 ;;
    --precision) need "$@"; precision=$2; shift 2 ;;
    --tolerance) need "$@"; tolerance=$2; shift 2 ;;
    --query) need "$@"; query=$2; shift 2 ;;
    -m | --method) need "$@"; method=$2; shift 2 ;;
    --stall) need "$@"; whole --stall "$2"; stall=$2; shift 2 ;;
    --manifold-rollouts) need "$@"; whole --manifold-rollouts "$2"; manifold_rollouts=$2; shift 2 ;;
    --power-rollouts) need "$@"; whole --power-rollouts "$2"; power_rollouts=$2; shift 2 ;;
    --generalization) need "$@"; gen_opts=$2; shift 2 ;;
    --stage2) need "$@"; stage2_opts=$2; shift 2 ;;
    --stage3) need "$@"; stage3_opts=$2; shift 2 ;;
    --no-add) add=0; shift ;;
    --keep) need "$@"; [ -d "$2" ] || die 2 "--keep: $2 is not a directory"; keep=$2; shift 2 ;;
    --log) need "$@"; [ -n "$2" ] || die 2 "--log: an empty file name"; log=$2; shift 2 ;;
    --resume) need "$@"; [ -n "$2" ] || die 2 "--resume: an empty file name"; resume=$2; shift 2 ;;
    -o | --output) need "$@"; [ -n "$2" ] || die 2 "-o: an empty file name"; output=$2; shift 2 ;;
    -q | --quiet) quiet=1; shift ;;
    -h | --help) usage; exit 0 ;;
    -V | --version) echo "$me (dmptk) $version"; exit 0 ;;
    -[dtemo]?*) o=$(printf '%s' "$1" | cut -c1-2) v=$(printf '%s' "$1" | cut -c3-); shift; set -- "$o" "$v" "$@" ;;
    -?*) die 2 "unknown option '$1' (see dmp-learn --help)" ;;
    *) die 2 "dmp-learn takes no FILE ('$1')" ;;
  esac
done
[ -n "$db" ] || die 2 "--db DIR is required"
[ -n "$target" ] || die 2 "--target is required"
{ [ "$env_given" = 1 ] && [ -n "$env" ]; } || die 2 "--env CMD is required"
[ -z "$precision" ] || [ -z "$tolerance" ] || die 2 "--precision and --tolerance are two goals; give one"
[ -z "$log" ] || [ -z "$resume" ] || die 2 "--resume FILE continues the log FILE; give no --log"
[ -z "$resume" ] || [ -f "$resume" ] || die 1 "$resume: cannot open the log to resume: No such file or directory"
[ -z "$log" ] || [ ! -e "$log" ] ||
  die 2 "the log $log exists: continue it with --resume $log, or remove it first (a log is never overwritten)"
[ -d "$db" ] || die 1 "$db: no such database (dmp-db init makes one)"
case $method in secant | const | fd) ;; *) die 2 "--method: '$method' is not one of fd, const, secant" ;; esac

work=$(mktemp -d "${TMPDIR:-/tmp}/dmp-learn.XXXXXX") || die 1 "cannot make a scratch directory"
trap 'rm -rf "$work"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# run STAGE TOOL ARG...: one stage's tool; its stderr (warnings, summary) is
# passed on, or, when it fails, its first line as dmp-learn's one line.
run() {
  _stage=$1
  shift
  "$@" 2> "$work/err"
  _status=$?
  if [ "$_status" -ne 0 ]; then
    _line=$(grep . "$work/err" | head -n 1)
    die "$_status" "stage $_stage: ${_line:-$1 failed with status $_status}"
  fi
  [ "$quiet" = 1 ] || cat "$work/err" >&2
}

# The query: given, or the target's values of the database's query names.
names=$(run 1 dmp-db list "$db") || exit $?
names=$(printf '%s\n' "$names" | sed -n 's/^# query=//p')
if [ -z "$query" ]; then
  query=$(printf '%s\n' "$target" | awk -F, -v names="$names" '
    { for (i = 1; i <= NF; i++) { eq = index($i, "="); v[substr($i, 1, eq - 1)] = substr($i, eq + 1) } }
    END { n = split(names, q, ","); s = ""
      for (i = 1; i <= n; i++) { if (!(q[i] in v)) { print "?" q[i]; exit } s = s (i > 1 ? "," : "") v[q[i]] }
      print s }')
  case $query in
    \?*) die 2 "the target does not name the query parameter '${query#?}' of $db: give --query" ;;
  esac
fi

goal=${tolerance:+--tolerance $tolerance}
goal=${goal:---precision ${precision:-0.01}}
common="--target $target${weights:+ --weights $weights}"
# The log options of the stages: stage 2 makes the log, stage 3 continues it.
logfile=${resume:-$log}
mode2=--resume mode3=--resume
[ -n "$resume" ] || mode2=--log
say() { [ "$quiet" = 1 ] || printf '%s: %s\n' "$me" "$*" >&2; }

# Stage 1: the generalization at the query (eq. 6), the first guess.
# shellcheck disable=SC2086 # option strings are lists of words
run 1 dmp-generalize --db "$db" $gen_opts --query "$query" > "$work/stage1.dmp"
say "stage 1: generalized the examples of $db at q = $query"

# Stage 2: on the manifold, from the query, until the goal or a stall.
# shellcheck disable=SC2086
run 2 manifold-learn -q --db "$db" $gen_opts --method "$method" $stage2_opts $common \
  --env "$env" $goal --start "$query" --stall "$stall" --max-rollouts "$manifold_rollouts" \
  ${logfile:+"$mode2" "$logfile" --log-section stage2} -o "$work/stage2.dmp"
meta() { sed -n "s/^# $1=//p" "$2" | head -n 1; }
result=$work/stage2.dmp
how="NOT reached in its budget"
[ "$(meta stalled "$result")" != 1 ] || how="stalled: the manifold does not hold the target"
[ "$(meta reached "$result")" != 1 ] || how=reached
say "stage 2: error $(meta learned_error "$result") after $(meta rollouts "$result") roll-outs, $how"

# Stage 3: only when stage 2 did not reach the goal; all of theta, from stage 2's best.
if [ "$(meta reached "$result")" != 1 ]; then
  # shellcheck disable=SC2086
  run 3 power-learn -q $stage3_opts $common --env "$env" $goal \
    --max-rollouts "$power_rollouts" ${logfile:+"$mode3" "$logfile" --log-section stage3} \
    -o "$work/stage3.dmp" < "$result"
  result=$work/stage3.dmp
  how="NOT reached"
  [ "$(meta reached "$result")" != 1 ] || how=reached
  say "stage 3: error $(meta learned_error "$result") after $(meta rollouts "$result") roll-outs, $how"
fi

# Stage 5: the learned movement joins the database (step 5 of the paper, "together with the
# parameters describing the task"), tagged as a demonstration is: with what it was measured to
# reach, the result's outcome (its metadata `outcome`) in the database's query names, not the
# target it aimed at (they differ by up to the goal's tolerance, or more when it was not
# reached). An outcome without a query name's column leaves the tag at the query. The log's
# section stage5 records it, so that a resumed run does not add it twice.
if [ "$add" = 1 ]; then
  if [ -n "$logfile" ] && grep -q '^# section=stage5$' "$logfile"; then
    say "stage 5: already added as example $(sed -n 's/^# added=//p' "$logfile" | tail -n 1) (the log says)"
  else
    tag=$(meta outcome "$result" | awk -F, -v names="$names" '
      { for (i = 1; i <= NF; i++) { eq = index($i, "="); v[substr($i, 1, eq - 1)] = substr($i, eq + 1) } }
      END { n = split(names, q, ","); s = ""
        for (i = 1; i <= n; i++) { if (!(q[i] in v)) exit; s = s (i > 1 ? "," : "") v[q[i]] }
        print s }')
    if [ -n "$tag" ]; then
      tagged="q = $tag, as measured (the query was $query)"
    else
      tag=$query tagged="q = $query (the outcome does not measure the query's $names)"
    fi
    run 5 dmp-run "$result" > "$work/learned.csv"
    id=$(run 5 dmp-db add "$db" --query "$tag" "$work/learned.csv") || exit $?
    [ -z "$logfile" ] || printf '# section=stage5\n# added=%s\n# query=%s\n# target_query=%s\n' \
      "$id" "$tag" "$query" >> "$logfile"
    say "stage 5: added to $db as example $id at $tagged"
  fi
fi

if [ -n "$keep" ]; then
  for f in stage1 stage2 stage3; do
    [ ! -e "$work/$f.dmp" ] || cp "$work/$f.dmp" "$keep/$f.dmp" || die 1 "--keep: cannot write $keep/$f.dmp"
  done
fi
if [ "$output" = - ]; then
  cat "$result"
else
  { cp "$result" "$output.tmp.$$" && mv "$output.tmp.$$" "$output"; } || die 1 "$output: cannot write"
fi

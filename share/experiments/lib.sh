# Sourced by the experiment scripts of share/experiments (POSIX sh).
# Usage in a script:  . "$(dirname "$0")/lib.sh"; setup "$@"
# or, for an experiment of independent runs, `experiment "$@"` (below).
# Arguments: BIN RESULTS DATA (absolute paths; the Makefile passes them).
# After setup: PATH has BIN first, DMPTK_DATA_DIR=DATA (throw-sim's robot),
# $work is a fresh scratch directory (removed on exit) and the current
# directory, and $results is where the tables go. Nothing is ever written
# into DATA: every database is a copy without its cache.

#
# The world (WORLD in the environment): kinematic (default) or dynamic. After
# setup, $throw_db is the throwing database of that world (data/throw-db, or
# data/throw-db-dynamic, tagged with where its examples land there) and
# $throw_sim the environment command (throw-sim, or throw-sim --physics
# mujoco); a script writes `$throw_sim`, unquoted, where it throws.
# Likewise $cup_db (data/cup-db, or data/cup-db-dynamic: the 3-D MuJoCo cup's
# demonstrations, tagged with the miss each reaches there) and $cup_sim
# (cup-sim, or cup-sim --physics mujoco); cup_query S gives the query a
# fraction S of the way from the short demonstration to the long one.
setup() {
  bin=$1 results=$2 data=$3
  case ${WORLD:-kinematic} in
    kinematic) throw_db=throw-db throw_sim=throw-sim cup_db=cup-db cup_sim=cup-sim ;;
    dynamic)
      throw_db=throw-db-dynamic throw_sim="throw-sim --physics mujoco"
      cup_db=cup-db-dynamic cup_sim="cup-sim --physics mujoco"
      ;;
    *) echo "$0: WORLD=$WORLD: kinematic or dynamic" >&2; exit 2 ;;
  esac
  [ -d "$bin" ] || { echo "$0: BIN=$bin is not a directory" >&2; exit 2; }
  PATH=$bin:$PATH DMPTK_DATA_DIR=$data
  export PATH DMPTK_DATA_DIR
  [ "${4:-}" = shard ] || mkdir -p "$results"
  work=$(mktemp -d "${TMPDIR:-/tmp}/dmptk-exp.XXXXXX")
  trap 'rm -rf "$work"' EXIT
  trap 'exit 130' INT TERM
  cd "$work" || exit 1
}

# The cup database's query name and its two demonstrations' queries (id 1
# short, id 2 long): cup_demos DIR sets cup_q, cup_q0, cup_q1.
cup_demos() {
  cup_q=$(meta query "$1/index.csv")
  cup_q0=$(awk -F, '/^#/ || !NF { next } !h { h = 1; next } $1 == 1 { print $2 }' "$1/index.csv")
  cup_q1=$(awk -F, '/^#/ || !NF { next } !h { h = 1; next } $1 == 2 { print $2 }' "$1/index.csv")
}
# cup_query S: the query q0 + S (q1 - q0) (S itself when q0 = 0 and q1 = 1).
cup_query() {
  awk -v s="$1" -v a="$cup_q0" -v b="$cup_q1" \
    'BEGIN { if (a == 0 && b == 1) print s; else printf "%.17g\n", a + s * (b - a) }'
}

# copy_db NAME DIR: a private copy of data/NAME (without the cache) as DIR.
copy_db() {
  cp -R "$data/$1" "$2"
  rm -rf "$2/cache" "$2/.lock"
}

# quad_targets SEED N [X0 W Y0 H]: N targets "i x y", uniform in the box
# [X0, X0+W] x [Y0, Y0+H] (default the bounding box 1.5+2, 0+0.5) and kept
# if strictly inside the quadrilateral of the paper's four demonstration
# targets (2,0) -> (3.5,0) -> (3.3,0.5) -> (1.5,0.5): the generator of
# bench/sample-efficiency.sh and tests/pipeline/first-throws.sh (seed 2010)
# and bench/inclination.sh (seed 2012, box 1.6 1.8 0.05 0.4).
quad_targets() {
  awk -v seed="$1" -v n="$2" -v x0="${3:-1.5}" -v w="${4:-2}" -v y0="${5:-0}" -v h="${6:-0.5}" '
    function inside(x, y,   i, j, cx) {
      for (i = 0; i < 4; i++) { j = (i + 1) % 4
        cx = (px[j] - px[i]) * (y - py[i]) - (py[j] - py[i]) * (x - px[i]); if (cx <= 0) return 0 }
      return 1 }
    BEGIN { srand(seed); split("2 3.5 3.3 1.5", a, " "); split("0 0 0.5 0.5", b, " ")
      for (i = 0; i < 4; i++) { px[i] = a[i + 1]; py[i] = b[i + 1] }
      k = 0; while (k < n) { x = x0 + w * rand(); y = y0 + h * rand()
        if (inside(x, y)) { k++; printf "%d %.4f %.4f\n", k, x, y } } }'
}

# meta KEY FILE: the value of the metadata line "# KEY=..." of a table.
meta() {
  sed -n "s/^# $1=//p" "$2" | head -n 1
}

# rows FILE: the data rows of a text table (no metadata, header or blanks).
rows() {
  grep -v '^#' "$1" | grep . | tail -n +2
}

# column NAME LOG: the number of the column NAME in the header of the table LOG (a
# roll-out log's columns end error,reward,check: look them up by name).
column() {
  grep -v '^#' "$2" | grep . | head -n 1 | tr , '\n' | grep -nx "$1" | cut -d: -f1
}

# landing: read a throw-outcome table, print "landed x y angle" of its last row.
landing() {
  grep -v '^#' | grep . | tail -n 1 | awk -F, '{ print $1, $2, $3, $4 }'
}

# The awk function library for the aggregations (mean, sample sd, median
# of a sorted copy). Use as: awk "$AWKLIB"' ...program...'
# shellcheck disable=SC2034 # used by the scripts that source this file
AWKLIB='
function mean(v, n,   i, s) { s = 0; for (i = 1; i <= n; i++) s += v[i]; return n ? s / n : 0 }
function sd(v, n,   i, m, s) { if (n < 2) return 0; m = mean(v, n); s = 0
  for (i = 1; i <= n; i++) s += (v[i] - m) ^ 2; return sqrt(s / (n - 1)) }
function median(v, n,   i, j, t, w) { for (i = 1; i <= n; i++) w[i] = v[i]
  for (i = 2; i <= n; i++) { t = w[i]; for (j = i - 1; j >= 1 && w[j] > t; j--) w[j + 1] = w[j]; w[j + 1] = t }
  return n ? (n % 2 ? w[(n + 1) / 2] : (w[n / 2] + w[n / 2 + 1]) / 2) : 0 }
function quantile(v, n, p,   i, j, t, w, k) { for (i = 1; i <= n; i++) w[i] = v[i]
  for (i = 2; i <= n; i++) { t = w[i]; for (j = i - 1; j >= 1 && w[j] > t; j--) w[j + 1] = w[j]; w[j + 1] = t }
  k = int(p * n + 0.999999); if (k < 1) k = 1; if (k > n) k = n; return w[k] }
function max(v, n,   i, m) { m = v[1]; for (i = 2; i <= n; i++) if (v[i] > m) m = v[i]; return m }
'

# world_md FILE: a figure's summary row names the command of its world: in the
# dynamic world every throw-sim is throw-sim --physics mujoco, every make
# target FIG is FIG-dynamic (the kinematic rows are left as they are).
world_md() {
  [ "${WORLD:-kinematic}" = dynamic ] || return 0
  sed -e 's/throw-sim/throw-sim --physics mujoco/g' -e 's/(`make \([a-z0-9]*\)`)/(`make \1-dynamic`)/g' \
    "$1" > "$1.world" && mv "$1.world" "$1"
}

# publish FILE...: copy finished tables from $work into $results, each under
# a temporary name first and then renamed, so a killed run leaves no half
# table that make would take for a finished one.
publish() {
  for f in "$@"; do
    cp "$f" "$results/.$(basename "$f").tmp.$$"
    mv "$results/.$(basename "$f").tmp.$$" "$results/$(basename "$f")"
  done
}

# experiment BIN RESULTS DATA [MODE...]: the driver of an experiment made of
# independent runs, which share/sweep.sh can spread over shards. The script
# defines
#   prepare          the set-up every mode shares, in $work (databases, targets)
#   plan             prints the runs, one line each (the arguments of a run),
#                    in run order; a run's seed, if any, is among them
#   run_one ARG...   one run: appends its results to files in $out (a fresh
#                    directory per run), one file per stream, the streams
#                    named in $STREAMS
#   gather           makes the tables from streams/NAME, the concatenation of
#                    every run's NAME in run order, and publishes them
# then calls `experiment "$@"`. Modes:
#   (none)           every run here, one after another, then the gather
#   shard K N        the runs r = 1, 2, ... of the plan with (r - 1) % N = K;
#                    prints their records on stdout, writes nothing else
#   gather FILE...   merges the records of all the shards (any order, any
#                    number of files) by run number and gathers; fails unless
#                    every run of the plan is there exactly once
# A record is "r<TAB>stream<TAB>line", and "r<TAB>.<TAB>" ends run r. Since a
# run does not depend on its shard, and the merge is in run order, every way
# of sharding gives the same tables, byte for byte.
experiment() {
  _efrom=$PWD   # a relative FILE of gather is relative to where the script was started
  setup "$1" "$2" "$3" "${4:-}"
  _emode=${4:-all}
  [ $# -lt 4 ] || shift 4
  prepare
  plan > runs.plan
  case $_emode in
    all) shard_records 0 1 > records; merge_records records ;;
    shard)
      case ${1:-}/${2:-} in *[!0-9/]* | /* | */) echo "$0: shard K N: two numbers" >&2; exit 2 ;; esac
      shard_records "$1" "$2" ;;
    gather)
      [ $# -ge 1 ] || { echo "$0: gather FILE..." >&2; exit 2; }
      _en=$#
      for _ef in "$@"; do case $_ef in /*) set -- "$@" "$_ef" ;; *) set -- "$@" "$_efrom/$_ef" ;; esac; done
      shift "$_en"
      merge_records "$@" ;;
    *) echo "$0: unknown mode $_emode (shard K N, gather FILE...)" >&2; exit 2 ;;
  esac
}

shard_records() {
  _er=0
  while read -r _eline; do
    _er=$((_er + 1))
    [ $(((_er - 1) % $2)) -eq "$1" ] || continue
    out=$work/out.$_er
    mkdir "$out"
    # shellcheck disable=SC2086 # a plan line is the list of a run's arguments
    run_one $_eline < /dev/null >&2   # stdout is the records
    for _es in $STREAMS; do
      [ ! -e "$out/$_es" ] || awk -v r="$_er" -v s="$_es" '{ print r "\t" s "\t" $0 }' "$out/$_es"
    done
    printf '%d\t.\t\n' "$_er"
    rm -rf "$out"
  done < runs.plan
}

merge_records() {
  mkdir streams
  for _es in $STREAMS; do : > "streams/$_es"; done
  LC_ALL=C sort -s -t '	' -k1,1n "$@" | awk -F '\t' -v n="$(wc -l < runs.plan)" -v streams="$STREAMS" '
    BEGIN { k = split(streams, a, " "); for (j = 1; j <= k; j++) ok[a[j]] = 1 }
    $2 == "." { if (ended[$1]++) { print "merge: run " $1 " twice" > "/dev/stderr"; bad = 1 }; next }
    !($2 in ok) || $1 !~ /^[0-9]+$/ { print "merge: not a record: " $0 > "/dev/stderr"; bad = 1; next }
    { t = $0; sub(/^[^\t]*\t[^\t]*\t/, "", t); print t > ("streams/" $2) }
    END { for (r = 1; r <= n; r++) if (!ended[r]) { print "merge: run " r " of " n " is missing" > "/dev/stderr"; bad = 1 }
      for (r in ended) if (r + 0 < 1 || r + 0 > n) { print "merge: run " r " is not in the plan" > "/dev/stderr"; bad = 1 }
      exit bad }' || { echo "$0: the shards do not make the whole plan" >&2; exit 1; }
  gather
}

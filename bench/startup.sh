#!/bin/sh
# The tools' start-up (issue 16, item 4: <= 3 ms): `perf stat -r RUNS` of each tool's --help and
# of dmp-run on one small table (3 DOF, 3 basis functions, 241 samples written), beside two
# baselines, /bin/true (dynamically linked, libc only) and a static C hello-world (no dynamic
# loader at all). Prints one table row per command: task-clock (CPU time), wall time and page
# faults, means over RUNS with perf's +- (the standard error of the mean, in %).
#
# Usage: sh bench/startup.sh [BIN_DIR]   (default build/release/bin, a Release build)
#   RUNS=200 (default); EXTRA="name=program ...", more rows of `program --help` (e.g. another
#   build's tools: EXTRA="old-dmp-run=/path/to/dmp-run"). Empty by default.
# Run it as root to get nice -n -20 (the numbers are then close to an unloaded machine's even
# when other work runs at a lower priority); otherwise it runs at the current priority.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-$here/../build/release/bin}
bin=$(cd "$bin" && pwd)
runs=${RUNS:-200}
command -v perf > /dev/null || { echo "startup.sh: needs perf (Debian's linux-perf)" >&2; exit 2; }
[ -x "$bin/dmp-run" ] || { echo "startup.sh: no $bin/dmp-run" >&2; exit 2; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# As root: a session of its own (setsid), so a scheduler autogroup of its own, given nice -20
# too (the kernel shares the CPUs between autogroups first, then by nice within each).
root=no
[ "$(id -u)" -eq 0 ] && root=yes
high() {
  if [ $root = yes ]; then
    setsid -w sh -c 'echo -20 > /proc/self/autogroup 2> /dev/null; exec nice -n -20 "$@"' sh "$@"
  else
    "$@"
  fi
}

# The static hello-world, if a C compiler is there.
hello=""
if command -v cc > /dev/null; then
  printf '#include <stdio.h>\nint main(void) { puts("hello"); return 0; }\n' > "$scratch/hello.c"
  cc -O2 -static "$scratch/hello.c" -o "$scratch/hello-static" 2> /dev/null &&
    hello="$scratch/hello-static"
fi
"$bin/dmp-fit" --basis 3 "$here/../data/demos/min-jerk.csv" > "$scratch/small.dmp"

row() {  # name, command...: one row of the table
  name=$1
  shift
  high perf stat -r "$runs" -e task-clock,page-faults -o "$scratch/stat" "$@" > /dev/null 2>&1 ||
    { printf '| %s | failed | | |\n' "$name"; return; }
  awk -v name="$name" '
    /task-clock/ { cpu = $1; for (i = 1; i <= NF; ++i) if ($i == "+-") cpu_e = $(i + 1) }
    /page-faults/ { faults = $1 }
    /seconds time elapsed/ { wall = $1 * 1000; wall_e = $NF; sub(/\)/, "", wall_e)
                             for (i = 1; i <= NF; ++i) if ($i == "(") wall_e = $(i + 2) }
    END { printf "| %s | %.2f ms (%s) | %.2f ms (%s) | %s |\n", name, cpu, cpu_e, wall, wall_e,
                 faults }' "$scratch/stat"
}

priority="current priority"
[ $root = yes ] && priority="nice -n -20 in an autogroup at -20"
echo "perf stat -r $runs, $priority; $(uname -r); load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| command | task-clock (+-) | wall (+-) | page faults |"
echo "|---|---|---|---|"
row "/bin/true" /bin/true
[ -n "$hello" ] && row "static C hello-world" "$hello"
row "dmp-run of one small table" "$bin/dmp-run" "$scratch/small.dmp"
for tool in dmp-run dmp-fit dmp-db dmp-generalize manifold-learn power-learn throw-sim \
  track-ball cup-sim; do
  [ -x "$bin/$tool" ] && row "$tool --help" "$bin/$tool" --help
done
for extra in ${EXTRA:-}; do
  row "${extra%%=*}" "${extra#*=}" --help
done

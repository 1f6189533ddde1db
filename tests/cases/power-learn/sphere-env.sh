# The sphere environment of the numbered cases (each cmd copies it in as
# env.sh; a file outside a numbered directory is not a case). For each
# trajectory table on standard input (comment lines, the header t,<dofs>,
# rows; a blank line or the end of the input ends it) it answers one outcome
# row, flushed: the trajectory's final sample, one column per DOF named as the
# DOF (the header before the first row). With --target x1=a,x2=b,... the
# learner's error is then the Euclidean distance of the final position to
# (a, b, ...): a sphere around the target. With zero weights the final
# position of a DMP is its goal to within 1e-9 of the amplitude (the
# transient (1 + 24 t/tau) exp(-24 t/tau) of alpha_z = 48 has decayed), so
# that with --learn g the error is that of the goals. A table whose first
# column is not t ends it with status 3 before it answers. Every trajectory
# received appends its number to the file `seen`.
# Usage: sh env.sh [N] -- with N, exit after N answers.
# One awk for the whole stream; mawk reads ahead on a pipe unless it is
# given -W interactive (which other awks do not take, and do not need).
i=
[ -z "$(awk -W interactive 'BEGIN { }' 2>&1 < /dev/null)" ] && i='-W interactive'
exec awk $i -v limit="${1:-0}" '
function answer() {
  if (header == "") return
  n++; print n >> "seen"; close("seen")
  if (substr(header, 1, 2) != "t,") exit 3
  if (n == 1) print substr(header, 3)
  print substr(last, index(last, ",") + 1); fflush()
  header = ""
  if (n == limit + 0) exit 0
}
/^#/ { next }
/^[ \t]*$/ { answer(); next }
header == "" { header = $0; next }
{ last = $0 }
END { answer() }'

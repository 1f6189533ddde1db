# The Rosenbrock environment of the numbered cases (each cmd copies it in as
# env.sh; a file outside a numbered directory is not a case). For each
# trajectory table of the two DOFs x1, x2 on standard input (comment lines,
# the header t,x1,x2, rows; a blank line or the end of the input ends it) it
# answers one outcome row r1,r2, flushed, from the final sample (x1, x2):
#   r1 = 10 (x2 - x1^2),  r2 = 1 - x1
# so that with --target r1=0,r2=0 the learner's error squared is Rosenbrock's
# function 100 (x2 - x1^2)^2 + (1 - x1)^2, 0 at (1, 1) only. With zero
# weights and --learn g, (x1, x2) are the DMP's goals to within 1e-9 (see
# sphere-env.sh). A table of other columns ends it with status 3 before it
# answers. Every trajectory received appends its number to the file `seen`.
# Usage: sh env.sh
# One awk for the whole stream (mawk: -W interactive, see sphere-env.sh).
i=
[ -z "$(awk -W interactive 'BEGIN { }' 2>&1 < /dev/null)" ] && i='-W interactive'
exec awk $i '
function answer() {
  if (header == "") return
  n++; print n >> "seen"; close("seen")
  if (header != "t,x1,x2") exit 3
  if (n == 1) print "r1,r2"
  split(last, v, ",")
  printf "%.17g,%.17g\n", 10 * (v[3] - v[2] * v[2]), 1 - v[2]; fflush()
  header = ""
}
/^#/ { next }
/^[ \t]*$/ { answer(); next }
header == "" { header = $0; next }
{ last = $0 }
END { answer() }'

# The environment of these cases: answers each trajectory (t, then the DOFs)
# with its final sample, one column per DOF named as the DOF. With the start
# of these cases (input: g = (1, 1), zero weights) and --target x1=1,x2=1
# the error of roll-out 1 is 1.3e-9: the run would end there, reached.
i=
[ -z "$(awk -W interactive 'BEGIN { }' 2>&1 < /dev/null)" ] && i='-W interactive'
exec awk $i '
function answer() {
  if (header == "") return
  if (!n++) print substr(header, index(header, ",") + 1)
  print substr(last, index(last, ",") + 1); fflush()
  header = ""
}
/^#/ { next }
/^$/ { answer(); next }
header == "" { header = $0; next }
{ last = $0 }
END { answer() }'

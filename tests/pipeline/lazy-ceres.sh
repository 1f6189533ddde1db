#!/bin/sh
# Ceres Solver is loaded only by what calls it (libcore/internal/ceres_module.hpp): dmp-run and
# dmp-fit --method ls do not load libdmptk_ceres.so, Ceres or glog (the dynamic loader's list,
# LD_DEBUG=files); dmp-fit --method ceres loads the module and fits; and without the module
# beside the tool, --method ls still works while --method ceres fails with exit 1 and a message
# naming the module. The tools hold a static libdmptk and the module does not link libdmptk.so
# (doc/design.md §2, "Linking"): no tool loads libdmptk.so, so there is one copy of libdmptk.
set -u
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
fail=0
demo="$DMPTK_SOURCE/data/demos/min-jerk.csv"
bin=$(dirname "$(command -v dmp-fit)")
loaded() {  # the shared objects the loader opened, from LD_DEBUG=files on stderr
  grep -o 'file=[^ ]*' "$1" | sed 's/^file=//; s|.*/||' | sort -u
}
LD_DEBUG=files dmp-run --help > /dev/null 2> run.err || { echo "dmp-run --help failed"; fail=1; }
LD_DEBUG=files dmp-fit --basis 5 "$demo" > ls.dmp 2> ls.err || { echo "dmp-fit ls failed"; fail=1; }
for f in run.err ls.err; do
  if loaded $f | grep -E 'ceres|glog|gflags|lapack|blas|cholmod'; then
    echo "$f: a tool that does not call Ceres loaded the above"
    fail=1
  fi
done
LD_DEBUG=files dmp-fit --basis 5 --method ceres "$demo" > ceres.dmp 2> ceres.err ||
  { echo "dmp-fit --method ceres failed"; fail=1; }
loaded ceres.err | grep -qx 'libdmptk_ceres.so' ||
  { echo "dmp-fit --method ceres did not load libdmptk_ceres.so"; fail=1; }
grep -q '^# fit=ceres' ceres.dmp || { echo "no ceres fit written"; fail=1; }
for f in run.err ls.err ceres.err; do
  if loaded $f | grep -E '^libdmptk(_world)?\.so'; then
    echo "$f: a tool that holds libdmptk loaded the above (a second copy)"
    fail=1
  fi
done

# The tool without the module, in a tree of its own.
mkdir -p alone/bin alone/lib
cp "$bin/dmp-fit" alone/bin/
alone/bin/dmp-fit --basis 5 "$demo" > alone.dmp 2> alone.err ||
  { echo "dmp-fit ls without the module failed:"; cat alone.err; fail=1; }
cmp -s alone.dmp ls.dmp || { echo "dmp-fit ls without the module wrote another fit"; fail=1; }
alone/bin/dmp-fit --basis 5 --method ceres "$demo" > /dev/null 2> missing.err
rc=$?
[ $rc -eq 1 ] || { echo "dmp-fit --method ceres without the module: exit $rc, not 1"; fail=1; }
grep -q 'cannot load libdmptk_ceres.so' missing.err ||
  { echo "no message naming the module:"; cat missing.err; fail=1; }
[ $(wc -l < missing.err) -eq 1 ] || { echo "more than one line on stderr:"; cat missing.err; fail=1; }
exit $fail

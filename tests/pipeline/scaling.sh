#!/bin/sh
# Temporal scaling through the tools: dmp-run --tau 2tau --dt 2dt gives
# y'(2t) = y(t) to 1e-9 of the range, and with the same dt to 1e-5 of the range.
set -eu
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
dmp-fit "$DMPTK_SOURCE/data/demos/sine-ramp.csv" > "$w/m.dmp"
tau=$(awk -F, '/^tau,/{getline; print $1; exit}' "$w/m.dmp")
tau2=$(awk -v t="$tau" 'BEGIN{printf "%.17g", 2*t}')
dmp-run --dt 0.004 < "$w/m.dmp" | grep -v '^#' | grep . > "$w/a"
dmp-run --dt 0.008 --tau "$tau2" < "$w/m.dmp" | grep -v '^#' | grep . > "$w/b"
dmp-run --dt 0.004 --tau "$tau2" < "$w/m.dmp" | grep -v '^#' | grep . | awk 'NR==1 || NR%2==0' > "$w/c"
compare() { # file1 file2 bound-relative-to-range label
  paste -d, "$1" "$2" | awk -F, -v bound="$3" -v label="$4" '
    NR==1 {n=NF/2; next}
    {for (j=2;j<=n;j++) {d=$j-$(j+n); if (d<0) d=-d; if (d>worst) worst=d;
                          if (NR==2||$j<lo[j]) lo[j]=$j; if (NR==2||$j>hi[j]) hi[j]=$j}}
    END {range=0; for (j=2;j<=n;j++) if (hi[j]-lo[j]>range) range=hi[j]-lo[j];
         printf "%s: worst %.3g of range %.3g (bound %g)\n", label, worst, range, bound*range;
         exit !(worst <= bound*range)}'
}
test "$(wc -l < "$w/a")" -eq "$(wc -l < "$w/b")"
compare "$w/a" "$w/b" 1e-9 "tau x2, dt x2"
compare "$w/a" "$w/c" 1e-5 "tau x2, same dt"

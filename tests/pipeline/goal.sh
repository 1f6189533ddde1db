#!/bin/sh
# A changed goal (--goal) is reached to within 1e-3 of the range by 1.5 tau,
# for every DOF of every clean shipped demonstration.
set -eu
fail=0
for demo in min-jerk overshoot sine-ramp joints-7dof-500hz; do
  f=$DMPTK_SOURCE/data/demos/$demo.csv
  dofs=$(grep -v '^#' "$f" | head -1 | cut -d, -f2-)
  goals=$(echo "$dofs" | tr ',' '\n' | awk '{printf "%s%s=%g", (NR>1?",":""), $1, 0.3*NR-0.5}')
  last=$(dmp-fit "$f" | dmp-run --goal "$goals" --duration 1.5tau | grep -v '^#' | grep . | tail -1)
  ranges=$(grep -v '^#' "$f" | awk -F, 'NR>1 && NF>0{nf=NF; for(j=2;j<=NF;j++){if(NR==2||$j<lo[j])lo[j]=$j; if(NR==2||$j>hi[j])hi[j]=$j}} END{for(j=2;j<=nf;j++) printf "%s%.17g", (j>2?",":""), hi[j]-lo[j]}')
  echo "$last|$ranges" | awk -F'|' -v demo="$demo" '{
      n=split($1,y,","); split($2,r,",");
      for (j=2;j<=n;j++) {g=0.3*(j-1)-0.5; e=y[j]-g; if (e<0) e=-e; bad=e>1e-3*r[j-1];
        printf "%s %s DOF %d: |y(1.5tau)-g| = %.3g (bound %.3g)\n", bad?"FAIL":"ok", demo, j-1, e, 1e-3*r[j-1];
        if (bad) fails++}
      exit fails>0}' || fail=1
done
exit $fail

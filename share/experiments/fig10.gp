# Fig. 10: ball in a cup, 4 experiments per string length (fig10.csv and
# fig10-mean.csv), the secant method.
W = 1300; H = 500; load here.'/term.gp'
f = results.'/fig10.csv'
g = results.'/fig10-mean.csv'
sel(r, e, v) = ($1 == r && strcol(2) eq "secant" && $3 == e) ? v : NaN
selm(r, v) = ($1 == r && strcol(2) eq "secant") ? v : NaN
starts = "0.2 0.4 0.6 0.8"
# The dynamic world (results in .../dynamic): the 3-D MuJoCo cup.
dynamic = strstrt(results, "/dynamic") > 0 && strstrt(results, "/dynamic") == strlen(results) - 7
sim = dynamic ? "cup-sim --physics mujoco" : "cup-sim"
db = dynamic ? "cup-db-dynamic" : "cup-db"
set multiplot layout 1,2 title "Fig. 10: ball in a cup, 4 experiments (starts s_0 = 0.2, 0.4, 0.6, 0.8; ".sim." has no noise), manifold-learn --method secant"
set xlabel "roll-outs"
set ylabel "|miss| (m)"
set yrange [0:*]
set xrange [0.5:*]
set xtics 1
set offsets 0, 0.5, 0, 0
set key top right
do for [r in "0.37 0.35"] {
  rr = real(r)
  set title sprintf("string %s m (filled: caught)", r)
  plot for [e = 1:4] f using (sel(rr, e, $5)):(sel(rr, e, $9)) with linespoints pt 6 ps 1 title sprintf("s_0 = %s", word(starts, e)), \
       for [e = 1:4] f using (sel(rr, e, $5)):(sel(rr, e, $7 == 1 ? $9 : NaN)) with points pt 7 ps 1.3 lc rgb "black" notitle, \
       g using (selm(rr, $3)):(selm(rr, $4)) with lines dt 2 lw 2 lc rgb "black" title "mean of the 4"
}
unset multiplot

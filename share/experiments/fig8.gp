# Fig. 8: learning to throw under simulated vision and repeatability noise
# (fig8.csv: precision, method, rollout, measured_mean, measured_sd,
# true_mean, true_sd).
W = 1300; H = 500; load here.'/term.gp'
f = results.'/fig8.csv'
sel(p, m, v) = ($1 == p && strcol(2) eq m) ? v : NaN
set multiplot layout 1,2 title "Fig. 8: throwing through the simulated camera, tracker and robot repeatability, 20 experiments (mean ± sd of the learner's best roll-out)"
set xlabel "roll-outs"
set ylabel "error (m)"
set yrange [0:0.12]
set key top right
# The precisions of the table (0.05 0.01; the dynamic world's 0.05 0.02), and whether it has the
# --repeats 3 runs (methods secant-r3, const-r3: the dynamic world).
precisions = system("tail -n +2 '".f."' | cut -d, -f1 | uniq | tr '\\n' ' '")
r3 = int(system("grep -c -- '-r3,' '".f."' || true"))
extra = int(r3) == 0 ? "" : \
  ', f using (sel(pp, "secant-r3", $3 - 0.1)):(sel(pp, "secant-r3", $6)):(sel(pp, "secant-r3", $7)) with yerrorlines lc rgb "#1f77b4" pt 5 ps 0.5 title "secant --repeats 3, true error", '. \
  'f using (sel(pp, "const-r3", $3 + 0.1)):(sel(pp, "const-r3", $6)):(sel(pp, "const-r3", $7)) with yerrorlines lc rgb "#ff7f0e" pt 5 ps 0.5 title "const --repeats 3, true error"'

do for [p in precisions] {
  pp = real(p)
  set title sprintf("learning to %s m", p)
  set arrow 1 from graph 0, first pp to graph 1, first pp nohead dt 2 lc rgb "red"
  set xrange [0.5:*]
  plot f using (sel(pp, "secant", $3 - 0.05)):(sel(pp, "secant", $6)):(sel(pp, "secant", $7)) with yerrorlines lc rgb "#2ca02c" pt 7 ps 0.5 title "secant, true error", \
       f using (sel(pp, "secant", $3 - 0.05)):(sel(pp, "secant", $4)) with lines dt 2 lc rgb "#2ca02c" title "secant, measured by the tracker", \
       f using (sel(pp, "const", $3 + 0.05)):(sel(pp, "const", $6)):(sel(pp, "const", $7)) with yerrorlines lc rgb "#d62728" pt 7 ps 0.5 title "const, true error", \
       f using (sel(pp, "const", $3 + 0.05)):(sel(pp, "const", $4)) with lines dt 2 lc rgb "#d62728" title "const, measured by the tracker" @extra
}
unset multiplot

# Fig. 4: PoWER on the inclination task (fig4.csv).
W = 1500; H = 480; load here.'/term.gp'
f = results.'/fig4.csv'
set datafile columnheaders
set multiplot layout 1,3 title "Fig. 4: PoWER on the inclination task, 100 runs from the stage-2 result (34 parameters; mean ± sd of what the learner would return)"
set xlabel "roll-outs"
set logscale x
set xrange [1:3000]
set key top right
set title "position error"
set ylabel "m"
set yrange [0:*]
set arrow 1 from graph 0, first 0.01 to graph 1, first 0.01 nohead dt 2 lc rgb "red"
plot f using "rollout":"position_mean":"position_sd" with yerrorlines lc rgb "#1f77b4" pt 7 ps 0.5 title "|landing - target|"
set title "inclination error"
set ylabel "degrees"
set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc rgb "red"
plot f using "rollout":"angle_deg_mean":"angle_deg_sd" with yerrorlines lc rgb "#d62728" pt 7 ps 0.5 title "|angle - target angle|"
unset arrow 1
set title "runs within 0.01 m and 1 degree"
set ylabel "fraction of the 100 runs"
set yrange [0:1.05]
set key bottom right
plot f using "rollout":"reached" with linespoints lc rgb "#2ca02c" pt 7 ps 0.5 title "reached"
unset multiplot

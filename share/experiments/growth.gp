# Database growth (growth.csv and growth-test.csv).
W = 1300; H = 500; load here.'/term.gp'
f = results.'/growth.csv'
g = results.'/growth-test.csv'
set datafile columnheaders
set multiplot layout 1,2 title "Database growth: 30 new targets learned in sequence, each added to the database"
set xlabel "examples in the database"
set xrange [3.5:34.5]
set title "first-throw error (dmp-generalize, no learning)"
set ylabel "m"
set logscale y
set format y "10^{%L}"
set key top right
set arrow 1 from graph 0, first 0.01 to graph 1, first 0.01 nohead dt 2 lc rgb "red"
plot f using "db_size":"first_error" with points pt 7 lc rgb "#1f77b4" title "at the next target", \
     g using "db_size":"median" with linespoints pt 6 lc rgb "#d62728" title "100 test targets: median", \
     g using "db_size":"p90" with lines dt 2 lc rgb "#d62728" title "90th percentile", \
     g using "db_size":"max" with lines dt 3 lc rgb "#d62728" title "worst"
unset logscale y
set format y "%g"
unset arrow 1
set title "roll-outs to 0.01 m (manifold-learn, secant; open: not reached)"
set ylabel "roll-outs"
set yrange [0:6]
plot f using "db_size":(column("reached") == 1 ? column("rollouts") : NaN) with impulses lw 3 lc rgb "#2ca02c" title "reached", \
     f using "db_size":(column("reached") != 1 ? column("rollouts") : NaN) with points pt 6 ps 1.5 lc rgb "black" title "not reached (hull edge)"
unset multiplot

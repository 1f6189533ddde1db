# Fig. 5: three sequences of the ball-in-a-cup game (fig5.csv: swing, t,
# cup.x, cup.z, ball.x, ball.z; blocks 0 short, 1 long, 2 learned).
W = 1500; H = 560; load here.'/term.gp'
f = results.'/fig5.csv'
titles = "'a) demonstration 1, too short' 'b) demonstration 2, too long' 'c) learned (manifold-learn)'"
snap = 40      # rows between snapshots: 40 x 5 ms = 0.2 s
array tend[3]  # each swing's last time (before the ranges are set: stats honours them)
do for [s = 0:2] { stats f index s using 2 nooutput; tend[s + 1] = STATS_max }
# The dynamic world (results in .../dynamic): the 3-D MuJoCo cup.
dynamic = strstrt(results, "/dynamic") > 0 && strstrt(results, "/dynamic") == strlen(results) - 7
sim = dynamic ? "cup-sim --physics mujoco" : "cup-sim"
db = dynamic ? "cup-db-dynamic" : "cup-db"
set multiplot layout 1,3 title "Fig. 5: ball in a cup (".sim." --trace, 0.37 m string): cup and string every 0.2 s, paths of the cup's rim centre and of the ball, final ball position in yellow"
set size ratio -1
set xrange [-0.55:0.65]
set yrange [-0.55:0.62]
set xlabel "x (m)"
set ylabel "z (m)"
set key bottom right
do for [s = 0:2] {
  set title word(titles, s + 1)
  plot f index s every snap using 3:($4 - 0.108):($5 - $3):($6 - $4 + 0.108) with vectors nohead lc rgb "#999999" notitle, \
       f index s every snap using ($3 - 0.05):4:(0):(-0.075) with vectors nohead lc rgb "#555555" lw 1.5 notitle, \
       f index s every snap using ($3 + 0.05):4:(0):(-0.075) with vectors nohead lc rgb "#555555" lw 1.5 notitle, \
       f index s every snap using ($3 - 0.05):($4 - 0.075):(0.025):(-0.025) with vectors nohead lc rgb "#555555" lw 1.5 notitle, \
       f index s every snap using ($3 + 0.05):($4 - 0.075):(-0.025):(-0.025) with vectors nohead lc rgb "#555555" lw 1.5 notitle, \
       f index s every snap using ($3 - 0.025):($4 - 0.1):(0.05):(0) with vectors nohead lc rgb "#555555" lw 1.5 notitle, \
       f index s using 3:4 with lines lc rgb "#1f77b4" lw 1.5 title "cup (rim centre)", \
       f index s using 5:6 with lines lc rgb "#d62728" title "ball", \
       f index s every snap using 5:6:(0.025) with circles lc rgb "#d62728" notitle, \
       f index s using ($2 >= tend[s + 1] - 1e-9 ? $5 : NaN):6:(0.025) with circles fillstyle solid 1.0 border lc rgb "black" fc rgb "#ffd700" title "final ball position"
}
unset multiplot

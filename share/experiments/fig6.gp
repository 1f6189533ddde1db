# Fig. 6: demonstrated and learned cup trajectories (fig6.csv: swing, t, x,
# z; blocks 0 demonstration 1, 1 demonstration 2, 2 learned, 3 learned with
# the 0.35 m string).
W = 1500; H = 480; load here.'/term.gp'
f = results.'/fig6.csv'
names = "'demonstration 1 (short)' 'demonstration 2 (long)' 'learned, 0.37 m string' 'learned, 0.35 m string'"
colors = "#1f77b4 #d62728 #2ca02c #9467bd"
dashes = "1 1 1 2"
# The dynamic world (results in .../dynamic): the 3-D MuJoCo cup.
dynamic = strstrt(results, "/dynamic") > 0 && strstrt(results, "/dynamic") == strlen(results) - 7
sim = dynamic ? "cup-sim --physics mujoco" : "cup-sim"
db = dynamic ? "cup-db-dynamic" : "cup-db"
set multiplot layout 1,3 title "Fig. 6: demonstrated and learned trajectories of the cup (data/".db." and manifold-learn)"
set key bottom right
set xlabel "t (s)"
set title "x(t)"
set ylabel "x (m)"
plot for [s = 0:3] f index s using 2:3 with lines lc rgb word(colors, s + 1) dt int(word(dashes, s + 1)) lw 1.5 title word(names, s + 1)
set title "z(t)"
set ylabel "z (m)"
set key top left
plot for [s = 0:3] f index s using 2:4 with lines lc rgb word(colors, s + 1) dt int(word(dashes, s + 1)) lw 1.5 title word(names, s + 1)
set title "path in the x-z plane"
set xlabel "x (m)"
set ylabel "z (m)"
set size ratio -1
plot for [s = 0:3] f index s using 3:4 with lines lc rgb word(colors, s + 1) dt int(word(dashes, s + 1)) lw 1.5 title word(names, s + 1)
unset multiplot

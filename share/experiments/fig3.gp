# Fig. 3: throw length as a function of the query (fig3.csv, blocks of equal qx).
W = 1000; H = 1150; load here.'/term.gp'
f = results.'/fig3.csv'
set multiplot layout 3,1 title "Fig. 3: where the generalized throw lands, as a function of the query q\n(dmp-generalize | dmp-run | throw-sim; black: the demonstrations' quadrilateral, outside it the generalization extrapolates)"
set xlabel "query x (m)"
set ylabel "query y (m)"
set xrange [1.5:3.5]
set yrange [0:0.5]
set object 1 polygon from 2,0 to 3.5,0 to 3.3,0.5 to 1.5,0.5 to 2,0 front fillstyle empty border lc rgb "black" lw 2
set label 11 "q_1" at 2.0,0.03 front center
set label 12 "q_2" at 1.58,0.47 front center
set label 13 "q_3" at 3.44,0.03 front center
set label 14 "q_4" at 3.24,0.47 front center
set palette rgbformulae 33,13,10
set title "landing x (m)"
set cbrange [1.4:3.6]
plot f using 1:2:5 with image notitle
set title "landing y (m)"
set cbrange [-0.05:0.6]
plot f using 1:2:6 with image notitle
set title "|landing - query| (m)"
set cbrange [0:*]
set palette rgbformulae 7,5,15
plot f using 1:2:(sqrt($8 ** 2 + $9 ** 2)) with image notitle
unset multiplot

# Loaded by every plot of share/experiments: a PNG terminal of W x H pixels
# (pngcairo when this gnuplot has it, else png) writing to the file out,
# and comma-separated tables. The Makefile sets results, out and here.
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo size W,H enhanced font "Sans,10" linewidth 1.2
} else {
  set terminal png size W,H
}
set output out
set datafile separator ","
set grid lc rgb "#dddddd"

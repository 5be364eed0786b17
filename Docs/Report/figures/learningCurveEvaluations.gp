# Learning curves (mcsda report): the quick evaluation's normalised average reward (95 % CI) of
# the policies along each training, initialised (orange) and non-initialised (purple), against the
# expert team. Re-plot: gnuplot learningCurveEvaluations.gp
set datafile separator comma
set datafile columnheaders
set key bottom right
set xlabel "MCSDA iteration"
set ylabel "normalised average reward (95 % CI)"
set title "Learning curves: quick evaluations"
set offsets 10, 10, 0, 0
set grid ytics
do for [format in "png svg"] {
  if (format eq "png") { set terminal pngcairo size 900,540 font "sans,11" } else { set terminal svg size 900,540 font "sans,11" }
  set output "learningCurveEvaluations.".format
  plot "../data/learningCurveEvaluations.csv" using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb "#ff7f0e" title "initialised", \
       "" using 1:5:6:7 with yerrorlines lw 2 pt 5 lc rgb "#9467bd" title "non-initialised"
  unset output
}

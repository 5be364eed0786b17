# Learning curves (mcsda report): the mean V(s, a*) of the labelled states per MCSDA iteration,
# initialised learner (orange) and non-initialised (purple). Re-plot: gnuplot learningCurves.gp
set datafile separator comma
set datafile columnheaders
set key bottom right
set xlabel "MCSDA iteration"
set ylabel "mean V(s, a*) of the labelled states"
set title "Learning curves: mean value of the labelled states"
set grid ytics
do for [format in "png svg"] {
  if (format eq "png") { set terminal pngcairo size 900,540 font "sans,11" } else { set terminal svg size 900,540 font "sans,11" }
  set output "learningCurves.".format
  plot "../data/learningCurves.csv" using 1:2 with lines lw 2 lc rgb "#ff7f0e" title "initialised", \
       "" using 1:3 with lines lw 2 lc rgb "#9467bd" title "non-initialised"
  unset output
}

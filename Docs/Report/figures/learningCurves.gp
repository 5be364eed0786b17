# Learning curves (mcsda report): the mean V(s, a*) of the labelled states per MCSDA iteration,
# initialised learner (orange) and non-initialised (purple), thin, and their centred moving
# averages over 25 iterations, thick. Re-plot: gnuplot learningCurves.gp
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
  plot "../data/learningCurves.csv" using 1:2 with lines lw 0.5 lc rgb "#ffbb78" notitle, \
       "" using 1:3 with lines lw 0.5 lc rgb "#c5b0d5" notitle, \
       "" using 1:4 with lines lw 2.5 lc rgb "#ff7f0e" title "initialised (moving average, 25 iterations)", \
       "" using 1:5 with lines lw 2.5 lc rgb "#9467bd" title "non-initialised (moving average, 25 iterations)"
  unset output
}

# Fig. 5 (mcsda report): an initialised learner (orange) against a non-initialised one (purple),
# both after 300 iterations, head to head. Left: each defender's reward over the match time,
# averaged over the matches per second, then a centred moving average of 30 s.
# Right: the mean reward per match with its 95 % CI. Re-plot: gnuplot fig5Initialisation.gp
set datafile separator comma
set datafile columnheaders
do for [format in "png svg"] {
  if (format eq "png") { set terminal pngcairo size 1100,480 font "sans,11" } else { set terminal svg size 1100,480 font "sans,11" }
  set output "fig5Initialisation.".format
  set multiplot layout 1,2 title "Fig. 5: initialised (orange) against non-initialised (purple) learner"
  set key top left
  set grid ytics
  set xlabel "match time (s)"
  set ylabel "reward (centred moving average over 30 s)"
  set xrange [*:*]
  set style fill empty
  plot "../data/fig5Initialisation.csv" using 1:2 with lines lw 2 lc rgb "#ff7f0e" title "initialised", \
       "" using 1:3 with lines lw 2 lc rgb "#9467bd" title "non-initialised"
  set xlabel ""
  set ylabel "normalised average reward per match (95 % CI)"
  set xrange [-0.6:1.6]
  set style fill solid 0.8 noborder
  set boxwidth 0.6
  set xtics ("initialised" 0, "non-initialised" 1)
  plot "../data/fig5Summary.csv" every ::0::0 using (0):3 with boxes lc rgb "#ff7f0e" notitle, \
       "" every ::1::1 using (1):3 with boxes lc rgb "#9467bd" notitle, \
       "" every ::0::1 using 0:3:4:5 with yerrorbars lw 2 pt 0 lc rgb "#000000" title "95 % CI"
  unset xtics
  set xtics
  unset multiplot
  unset output
}

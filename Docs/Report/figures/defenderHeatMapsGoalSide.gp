# Where the defender of the MCSDA team stands against the expert team (mcsda report; issue 16's
# diagnosis): the share of its reward samples per 500 mm cell, with the baseline (imitation)
# policy and with the last iteration; on the field and relative to the ball, its own goal on the
# left (its team's frame). Re-plot: gnuplot defenderHeatMapsGoalSide.gp
set datafile separator comma
set datafile columnheaders
set size ratio -1
set palette defined (0 "#ffffff", 1 "#fdd49e", 3 "#fc8d59", 6 "#d7301f", 10 "#7f0000")
set cblabel "% of the samples"
set xrange [-5000:5000]
set yrange [-3500:3500]
set xtics 1500
set ytics 1500
unset key
do for [format in "png svg"] {
  if (format eq "png") { set terminal pngcairo size 1200,900 font "sans,10" } else { set terminal svg size 1200,900 font "sans,10" }
  set output "defenderHeatMapsGoalSide.".format
  set multiplot layout 2,2 title "goalSide preset: Where the defender stands (own goal on the left)"
  set title "imitation policy: position on the field (mm)"
  plot "../data/defenderHeatMapsGoalSide.csv" using 1:2:3 with image
  set title "last iteration: position on the field (mm)"
  plot "../data/defenderHeatMapsGoalSide.csv" using 1:2:4 with image
  set title "imitation policy: position relative to the ball (mm)"
  plot "../data/defenderHeatMapsGoalSide.csv" using 1:2:5 with image, "+" using (0):(0) with points pt 7 ps 1.5 lc rgb "#000000"
  set title "last iteration: position relative to the ball (mm)"
  plot "../data/defenderHeatMapsGoalSide.csv" using 1:2:6 with image, "+" using (0):(0) with points pt 7 ps 1.5 lc rgb "#000000"
  unset multiplot
  unset output
}

# Fig. 4 (mcsda report): the defenders' intercepted balls per iteration, head to head: the sums
# over all matches as bars (left), the ratio learner / non-learner with its bootstrap 95 % CI
# (right; the paper: "more than twice"). Re-plot: gnuplot fig4InterceptionsGoalSide.gp
set datafile separator comma
set datafile columnheaders
do for [format in "png svg"] {
  if (format eq "png") { set terminal pngcairo size 1100,480 font "sans,11" } else { set terminal svg size 1100,480 font "sans,11" }
  set output "fig4InterceptionsGoalSide.".format
  set multiplot layout 1,2 title "goalSide preset: Fig. 4: interceptions, learner (blue) and non-learner (orange)"
  set style fill solid 0.8 noborder
  set boxwidth 30
  set key top left
  set xlabel "MCSDA iterations of the learner"
  set ylabel "interceptions (sum over the matches)"
  set offsets 50, 50, 0, 0
  set yrange [0:*]
  set grid ytics
  plot "../data/fig4InterceptionsGoalSide.csv" using ($1-16):2 with boxes lc rgb "#1f77b4" title "learner", \
       "" using ($1+16):3 with boxes lc rgb "#ff7f0e" title "non-learner"
  set ylabel "ratio learner / non-learner (95 % CI)"
  set key bottom right
  plot "../data/fig4InterceptionsGoalSide.csv" using 1:10:11:12 with yerrorlines lw 2 pt 7 lc rgb "#1f77b4" title "ratio", \
       2 with lines dt 2 lc rgb "#555555" title "twice (the paper's claim)"
  unset multiplot
  unset output
}

# Fig. 3 (mcsda report): both defenders' normalised average reward per MCSDA iteration of the
# learner, head to head; error bars are the 95 % confidence intervals. Re-plot: gnuplot fig3RewardGoalSide.gp
set datafile separator comma
set datafile columnheaders
set key top left
set xlabel "MCSDA iterations of the learner"
set ylabel "normalised average reward (Eq. 1)"
set title "goalSide preset: Fig. 3: reward per iteration, learner (blue) against the non-learning defender (orange)"
set offsets 50, 50, 0, 0
set grid ytics
do for [format in "png svg"] {
  if (format eq "png") { set terminal pngcairo size 900,540 font "sans,11" } else { set terminal svg size 900,540 font "sans,11" }
  set output "fig3RewardGoalSide.".format
  plot "../data/fig3RewardGoalSide.csv" using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb "#1f77b4" title "learner (iteration i)", \
       "" using 1:5:6:7 with yerrorlines lw 2 pt 5 lc rgb "#ff7f0e" title "non-learner (iteration 0)"
  unset output
}

# Table 1 (mcsda report) as a bar chart: the learning team's goal difference per seed (its goals
# minus the non-learning team's, both sides of a seed together), mean with its 95 % CI, per
# iteration. Re-plot: gnuplot table1ScoresGoalSide.gp
set datafile separator comma
set datafile columnheaders
set style fill solid 0.8 noborder
set boxwidth 50
set key top left
set xlabel "MCSDA iterations of the learner"
set ylabel "goal difference per seed (learning - non-learning)"
set title "goalSide preset: Table 1: paired goal difference with 95 % CI"
set offsets 50, 50, 0, 0
set xzeroaxis lt -1
set grid ytics
do for [format in "png svg"] {
  if (format eq "png") { set terminal pngcairo size 900,540 font "sans,11" } else { set terminal svg size 900,540 font "sans,11" }
  set output "table1ScoresGoalSide.".format
  plot "../data/table1ScoresGoalSide.csv" using 1:7 with boxes lc rgb "#1f77b4" title "mean goal difference", \
       "" using 1:7:8:9 with yerrorbars lw 2 pt 0 lc rgb "#000000" title "95 % CI"
  unset output
}

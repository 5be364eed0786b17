# The initial state distribution of the roll-ins, each one's own warm-up (orange) against the bank
# of snapshots (blue): histograms of the first labelled state's playing time, ball x, ball y and
# score difference, as shares of the roll-ins. Data: mcsda starts --count 300 --csv rollInStarts.csv.
# Re-plot: gnuplot rollInStarts.gp
set datafile separator comma
set style fill solid 0.6 border -1
set grid ytics
set key top right
set ylabel "share of the roll-ins"
stats "rollInStarts.csv" using (strcol(1) eq "warmUp" ? 1 : 0) name "W" nooutput
n = W_sum
bin(x, width) = width * floor(x / width) + width / 2.0
do for [format in "png"] {
  set terminal pngcairo size 1600,400 font "sans,10"
  set output "rollInStarts.".format
  set multiplot layout 1,4 title "Roll-in start states: warm-up (orange) against the snapshot bank (blue), 300 roll-ins each"
  set xlabel "playing time (s)"
  set boxwidth 4
  plot "rollInStarts.csv" using (strcol(1) eq "warmUp" ? bin($3 / 1000.0, 10) - 2 : NaN):(1.0 / n) smooth frequency with boxes lc rgb "#ff7f0e" title "warm-up", \
       "" using (strcol(1) eq "snapshotBank" ? bin($3 / 1000.0, 10) + 2 : NaN):(1.0 / n) smooth frequency with boxes lc rgb "#1f77b4" title "bank"
  set xlabel "ball x in the learner's frame (mm)"
  set boxwidth 400
  set xtics 2000
  plot "rollInStarts.csv" using (strcol(1) eq "warmUp" ? bin($4, 1000) - 200 : NaN):(1.0 / n) smooth frequency with boxes lc rgb "#ff7f0e" title "warm-up", \
       "" using (strcol(1) eq "snapshotBank" ? bin($4, 1000) + 200 : NaN):(1.0 / n) smooth frequency with boxes lc rgb "#1f77b4" title "bank"
  set xlabel "ball y in the learner's frame (mm)"
  plot "rollInStarts.csv" using (strcol(1) eq "warmUp" ? bin($5, 1000) - 200 : NaN):(1.0 / n) smooth frequency with boxes lc rgb "#ff7f0e" title "warm-up", \
       "" using (strcol(1) eq "snapshotBank" ? bin($5, 1000) + 200 : NaN):(1.0 / n) smooth frequency with boxes lc rgb "#1f77b4" title "bank"
  set xlabel "score difference (learner team − opponent)"
  set boxwidth 0.4
  set xtics 1
  set key top left
  plot "rollInStarts.csv" using (strcol(1) eq "warmUp" ? $6 - 0.2 : NaN):(1.0 / n) smooth frequency with boxes lc rgb "#ff7f0e" title "warm-up", \
       "" using (strcol(1) eq "snapshotBank" ? $6 + 0.2 : NaN):(1.0 / n) smooth frequency with boxes lc rgb "#1f77b4" title "bank"
  unset xtics
  set xtics
  unset multiplot
  unset output
}

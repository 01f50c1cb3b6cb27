# gnuplot reports/stability/plot.gp  (run from the repository root after dem_stability)
set datafile separator ","
set terminal svg size 900,520 dynamic font "sans,12"
set output "reports/stability/dem_dt_sweep.svg"
set multiplot layout 1,2 title "DEM head-on impact at 0.1 m/s vs time step (Table 1 proppant)"
set logscale x
set xlabel "dt / t_c (elastic Hertz contact time)"
set grid
set key top left
set ylabel "relative restitution error"
set yrange [-0.5:1.5]
plot "reports/stability/dem_dt_sweep.csv" using 1:4 with linespoints title "pair, e = 0.3", \
     "" using 1:8 with linespoints title "wall, e = 0.24", \
     0.03 with lines dt 2 lc "gray" title "±3 %", -0.03 with lines dt 2 lc "gray" notitle
set ylabel "kinetic energy after / before (e = 1)"
set yrange [0.5:2.5]
plot "reports/stability/dem_dt_sweep.csv" using 1:5 with linespoints title "pair", \
     "" using 1:9 with linespoints title "wall", 1 with lines dt 2 lc "gray" notitle
unset multiplot

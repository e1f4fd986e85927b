#!/bin/sh
# experiments/tire_stiffness.sh [OUTDIR]: front and rear tire stiffness
# (k10, k11: 3e3..3e5 N/m, 40 x 40, log) against the body's largest
# response, the torso's peak |Y/y0|. Writes tires.csv and tires.png.
set -eu
. "$(dirname "$0")/common.sh"
"$wcfit" sweep "$top/params/foam.yaml" --vary front_tire_ground.k=3e3:3e5:40:log \
    --vary rear_tire_ground.k=3e3:3e5:40:log --observable torso -o "$out/tires.csv"
echo "wrote $out/tires.csv"
[ "$plot" = 1 ] || exit 0
scans "$out/tires.csv" "$out/tires.dat"
gnuplot <<GP
set terminal pngcairo size 900,700 font ",11"
set output "$out/tires.png"
set datafile separator ","
set logscale xy
set xlabel "front tire stiffness k10 (N/m)"
set ylabel "rear tire stiffness k11 (N/m)"
set title "params/foam.yaml: torso peak |Y/y0| (Table 2: k10 = 60000, k11 = 6000)"
set view map
set pm3d map
set palette rgbformulae 33,13,10
set key off
splot "$out/tires.dat" using 2:3:4 with pm3d
GP
echo "wrote $out/tires.png"

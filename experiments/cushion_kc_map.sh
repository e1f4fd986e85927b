#!/bin/sh
# experiments/cushion_kc_map.sh [OUTDIR]: seat/frame peak transmissibility
# and its frequency over cushion stiffness 1e4..1e6 N/m x damping 1e2..1e4
# N s/m (60 x 60, log), on the paper's model. Writes kc.csv and, with
# gnuplot, kc_peak.png and kc_freq.png (heat maps).
set -eu
. "$(dirname "$0")/common.sh"
"$wcfit" sweep "$top/params/foam.yaml" --vary cushion.k=1e4:1e6:60:log \
    --vary cushion.c=1e2:1e4:60:log --fmin 0.5 --fmax 15 --df 0.02 -o "$out/kc.csv"
echo "wrote $out/kc.csv"
[ "$plot" = 1 ] || exit 0
scans "$out/kc.csv" "$out/kc.dat"
for q in peak:4:"peak |seat/frame|" freq:5:"peak frequency (Hz)"; do
    name=${q%%:*} rest=${q#*:} col=${rest%%:*} label=${rest#*:}
    gnuplot <<GP
set terminal pngcairo size 900,700 font ",11"
set output "$out/kc_$name.png"
set datafile separator ","
set logscale xy
set xlabel "cushion stiffness k (N/m)"
set ylabel "cushion damping c (N s/m)"
set title "params/foam.yaml: seat/frame $label"
set view map
set pm3d map interpolate 0,0
set palette rgbformulae 33,13,10
set cblabel "$label"
set key off
splot "$out/kc.dat" using 2:3:$col with pm3d
GP
    echo "wrote $out/kc_$name.png"
done

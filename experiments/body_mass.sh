#!/bin/sh
# experiments/body_mass.sh [OUTDIR]: how the occupant's body mass (45-130
# kg, from Table 1's 81.33 kg; occupant.body_mass scales every segment)
# moves the seat/frame peak, with and without the tissue stiffness scaled
# along (occupant.scale_tissue). Writes body_mass.csv, body_mass_tissue.csv
# and body_mass.png.
set -eu
. "$(dirname "$0")/common.sh"
"$wcfit" sweep "$top/params/foam.yaml" --vary occupant.body_mass=45:130:35 \
    --df 0.01 -o "$out/body_mass.csv"
"$wcfit" sweep "$top/params/foam.yaml" --set occupant.scale_tissue=1 \
    --vary occupant.body_mass=45:130:35 --df 0.01 -o "$out/body_mass_tissue.csv"
echo "wrote $out/body_mass.csv $out/body_mass_tissue.csv"
[ "$plot" = 1 ] || exit 0
rows "$out/body_mass.csv" "$out/body_mass.dat"
rows "$out/body_mass_tissue.csv" "$out/body_mass_tissue.dat"
gnuplot <<GP
set terminal pngcairo noenhanced size 900,600 font ",11"
set output "$out/body_mass.png"
set datafile separator ","
set xlabel "occupant body mass (kg)"
set ylabel "seat/frame peak frequency (Hz)"
set y2label "peak |seat/frame| (–)"
set y2tics
set ytics nomirror
set grid
set key outside below
set title "params/foam.yaml: seat/frame peak against body mass (Table 1: 81.33 kg)"
plot "$out/body_mass.dat" using 2:4 with lines lw 2 title "frequency, tissue as Table 1 (left axis)", \
     "$out/body_mass_tissue.dat" using 2:4 with lines lw 2 dt 2 title "frequency, tissue scaled with mass (left axis)", \
     "$out/body_mass.dat" using 2:3 axes x1y2 with lines lw 2 title "peak, tissue as Table 1 (right axis)", \
     "$out/body_mass_tissue.dat" using 2:3 axes x1y2 with lines lw 2 dt 2 title "peak, tissue scaled (right axis)"
GP
echo "wrote $out/body_mass.png"

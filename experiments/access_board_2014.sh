#!/bin/sh
# experiments/access_board_2014.sh [OUTDIR]: the shipped wheelchair and
# occupant (params/foam_contact.yaml) driven at 1 m/s over the U.S. Access
# Board / HERL 2014 study's 9 engineered surfaces (data/access_board_2014/:
# 16 ft runways of 3/4 in slats, gaps of 0 to 2 in every 4, 8 or 12 in),
# its predicted seat-frame r.m.s. and VDV against the 76 users' measured
# means and SDs.  As the study measured: vertical, ISO 2631-1 Wk, at the
# seat frame (wcfit's frame mass), over the 16 ft runway (the front
# casters from its start to its end, 4.88 s), band-limited as its 100 Hz
# accelerometers were (a 4th-order Butterworth low-pass at 50 Hz before
# the weighting).  Writes predicted.csv and, with gnuplot, access_board.png
# (.svg); needs python3-scipy for the low-pass.  The wheelbase is 0.4 m
# (typical of a manual chair; the study's chairs were the users' own).
set -eu
. "$(dirname "$0")/common.sh"
model=$top/params/foam_contact.yaml
data=$top/data/access_board_2014
L=0.4 V=1 lead=0.5 len=4.8768
/usr/bin/python3 -c 'import scipy' 2>/dev/null || { echo "$0: needs python3-scipy" >&2; exit 2; }
echo "surface_id,gap_in,pitch_in,roughness_in_per_ft,rms_measured_ms2,rms_sd_ms2,rms_n,rms_frame_ms2,rms_seat_ms2,vdv_measured_ms175,vdv_sd_ms175,vdv_n,vdv_frame_ms175,vdv_seat_ms175,caster_lift_offs" >"$out/predicted.csv.tmp"
grep -v '^#' "$data/surfaces.csv" | awk -F, 'NR > 1 && $2 == "Engineered" { print $1, $3, $4, $5 }' |
while read -r id rough pitch gap; do
    if [ "$pitch" = none ]; then spec="slats:0:0.1016" pitch=0; else
        spec=$(awk -v g="$gap" -v p="$pitch" 'BEGIN { printf "slats:%.6g:%.6g", g * 0.0254, p * 0.0254 }'); fi
    dur=$(awk -v a="$lead" -v b="$len" -v l="$L" 'BEGIN { printf "%.6g", a + b + l + 0.5 }')
    "$wcfit" transient "$model" --surface "$spec" --speed "$V" --wheelbase "$L" --start "-$lead" \
        --duration "$dur" --events "$out/events_$id.csv" -o "$out/rows_$id.csv"
    # the runway's 4.88 s, low-passed as a 100 Hz recording
    /usr/bin/python3 - "$out/rows_$id.csv" "$out/rec_$id.csv" "$lead" "$len" <<'PY'
import sys
import numpy as np
from scipy import signal
rows = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
t0, t1 = float(sys.argv[3]), float(sys.argv[3]) + float(sys.argv[4])
sos = signal.butter(4, 50, fs=1000, output="sos")
f = signal.sosfilt(sos, rows["frame_acc_ms2"])
s = signal.sosfilt(sos, rows["seat_acc_ms2"])
keep = (rows["time_s"] >= t0 - 1e-9) & (rows["time_s"] <= t1 + 1e-9)
with open(sys.argv[2], "w") as out:
    out.write("time_s,frame,seat\n")
    for t, a, b in zip(rows["time_s"][keep], f[keep], s[keep]):
        out.write("%.6f,%.12g,%.12g\n" % (t - t0, a, b))
PY
    lifts=$(grep -c 'front_tire_ground,lift-off' "$out/events_$id.csv" || true)
    if [ "$pitch" = 0 ]; then fr=0 fv=0 sr=0 sv=0; else
        "$wcfit" evaluate "$out/rec_$id.csv" --channel frame,seat --format csv >"$out/eval_$id.csv"
        fr=$(awk -F, '$2 == "frame" && $3 == "aw_ms2" { print $4 }' "$out/eval_$id.csv")
        fv=$(awk -F, '$2 == "frame" && $3 == "vdv_ms175" { print $4 }' "$out/eval_$id.csv")
        sr=$(awk -F, '$2 == "seat" && $3 == "aw_ms2" { print $4 }' "$out/eval_$id.csv")
        sv=$(awk -F, '$2 == "seat" && $3 == "vdv_ms175" { print $4 }' "$out/eval_$id.csv")
    fi
    meas() { grep -v '^#' "$data/measured_wbv.csv" | awk -F, -v q="$1" -v r="$rough" '
        $1 == q && $2 == "Engineered" { d = $3 - r; if (d < 0) d = -d; if (d < 0.001) { print $4 "," $7 "," $10; exit } }'; }
    echo "$id,$gap,$pitch,$rough,$(meas rms),$fr,$sr,$(meas vdv),$fv,$sv,$lifts" >>"$out/predicted.csv.tmp"
done
mv "$out/predicted.csv.tmp" "$out/predicted.csv"
echo "wrote $out/predicted.csv"
[ "$plot" = 1 ] || exit 0
awk -F, 'NR > 1 { print $1, $5, $6, $8, $10, $11, $13 }' "$out/predicted.csv" >"$out/points.dat"
for term in "pngcairo size 1000,460 font 'Helvetica,11'" "svg size 1000,460 font 'Helvetica,11'"; do
    ext=$(echo "$term" | cut -d' ' -f1 | sed 's/pngcairo/png/')
    gnuplot <<GP
set terminal $term
set output "$out/access_board.$ext"
set multiplot layout 1,2 title "Access Board 2014 engineered surfaces, 1 m/s: seat frame, Wk, predicted vs 76 users (mean {/Symbol \261} SD)"
set key top left
set grid
set xlabel "measured (m/s^2)"
set ylabel "predicted, params/foam\\\\_contact.yaml (m/s^2)"
set xrange [0:6]
set yrange [0:6]
set size ratio 1
plot x title "equal" lc rgb "#999999" dt 2, \
     "$out/points.dat" using 2:4:3 with xerrorbars pt 7 ps 1.2 lc rgb "#1f77b4" title "r.m.s.", \
     "" using 2:4:(sprintf("%d", \$1)) with labels offset 1.2,0.6 notitle
set xlabel "measured (m/s^{1.75})"
set ylabel "predicted (m/s^{1.75})"
set xrange [0:12]
set yrange [0:12]
plot x title "equal" lc rgb "#999999" dt 2, \
     "$out/points.dat" using 5:7:6 with xerrorbars pt 5 ps 1.2 lc rgb "#d62728" title "VDV", \
     "" using 5:7:(sprintf("%d", \$1)) with labels offset 1.2,0.6 notitle
unset multiplot
GP
done
echo "wrote $out/access_board.png $out/access_board.svg"

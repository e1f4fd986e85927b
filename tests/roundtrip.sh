#!/bin/sh
# roundtrip.sh: recording -> transmissibility -> fit -> prediction, on a
# simulated test whose truth is known.  The 11-DOF model rides an ISO 8608
# class C road at 1 m/s for 10 minutes, sampled at 1 kHz (wcfit road
# --acceleration: one period of a random-phase process with the road's PSD
# over 0.5-80 Hz); respond --periodic gives its exact steady-state frame
# and seat accelerations.  Then, as a user would:
#  - respond --at frame, driven by the frame channel alone, reproduces the
#    seat channel (to the 12 digits printed);
#  - with white noise (sd 0.5 m/s^2, seed 1; Park-Miller + Box-Muller in
#    awk, so every awk gives the same numbers) on the seat channel only
#    (H1's assumption), estimate at 0.0625 Hz (every 2nd bin written, as
#    for hann): in at least 90 % of the bins with coherence >= 0.9 the
#    estimate lies within 2 sd of the model's exact seat/frame FRF (at this
#    resolution the bias of the sharpest resonance, 0.4 % at 2.4 Hz
#    noise-free, is below the random error; the sd column is the random
#    error alone);
#  - fit of cushion k and c to that estimate, started 40 % and 60 % off:
#    the 2-sigma (95.45 %) profile intervals cover the true 183200 N/m and
#    1689 N s/m, and chi2_red is near 1 (the sd are the right size).  Over
#    noise seeds 1-20 they covered k 20 times and c 19 times (with every
#    bin written, whose errors are correlated, the c interval covered too
#    rarely: its scatter was 1.5-2 times its standard error); fitted to
#    magnitude and phase (--fit both) they cover them too, and c's is over
#    5 times narrower (over noise seeds 1-20: scatter of c 9.3 N s/m
#    against 163 from |T| alone; covered k 20 times, c 19);
#  - evaluate of the noise-free recording: the seat's and frame's a_w
#    within 0.3 % and SEAT within 0.05 % of wcfit seat's spectral
#    prediction (the random phases give the PSD exactly in every bin: what
#    is left is the time-domain weighting's deviation from Annex A, which
#    evaluate reports, 1.4 % at 80 Hz at 1 kHz, and the quadrature), and VDV
#    within 3 % of seat's Gaussian (3 a_w^4 T)^1/4.
set -u
. "${top_srcdir:?}/tests/lib.sh"
model="$top_srcdir/params/foam.yaml"
expect "road" 0 "$WCFIT" road --road C --speed 1 --duration 600 --dt 0.001 --acceleration --seed 7 -o "$tmp/road.csv"
expect "respond at ground" 0 "$WCFIT" respond "$model" --input "$tmp/road.csv:acceleration_ms2" --periodic --select frame,seat -o "$tmp/sim.csv"
[ "$(hdr "$tmp/sim.csv")" = "time_s,frame,seat,ground" ] && ok || bad "sim header $(hdr "$tmp/sim.csv")"
[ "$(nrows "$tmp/sim.csv")" -ge 600000 ] && ok || bad "sim rows $(nrows "$tmp/sim.csv")"
# the occupant above the measured frame
expect "respond at frame" 0 "$WCFIT" respond "$model" --input "$tmp/sim.csv:frame" --at frame --periodic --select seat,head -o "$tmp/above.csv"
[ "$(hdr "$tmp/above.csv")" = "time_s,seat,head,frame" ] && ok || bad "above header $(hdr "$tmp/above.csv")"
paste -d, "$tmp/sim.csv" "$tmp/above.csv" | awk -F, '/^#/ || /^time/ { next }
    { d = $3 - $6; if (d < 0) d = -d; if (d > m) m = d; a = $3 < 0 ? -$3 : $3; if (a > s) s = a }
    END { printf "respond --at frame: largest |seat difference| %.3g of a largest |seat| %.3g\n", m, s > "/dev/stderr"; exit !(m <= 1e-9 * s) }' && ok || bad "respond --at frame does not reproduce the seat"
# a measurement: noise on the seat channel
awk -v seed=1 -v sd=0.5 -v col=3 'BEGIN { FS = OFS = ","; s = seed; pi = atan2(0, -1) }
    function u() { s = (16807 * s) % 2147483647; return s / 2147483647 }
    /^#/ { print; next }
    !hdr { hdr = 1; print; next }
    { if (!have) { r = sqrt(-2 * log(u())); t = 2 * pi * u(); g = r * cos(t); g2 = r * sin(t); have = 1 }
      else { g = g2; have = 0 }
      $col = sprintf("%.12g", $col + sd * g); print }' "$tmp/sim.csv" >"$tmp/noisy.csv"
expect "estimate" 0 "$WCFIT" estimate "$tmp/noisy.csv" --input frame --response seat --resolution 0.0625 --fmin 1 --fmax 20 --observable seat_transmissibility -o "$tmp/est.csv"
expect "exact frf" 0 "$WCFIT" frf "$model" --fmin 1 --fmax 20 --df 0.125 --select seat_transmissibility -o "$tmp/frf.csv"
grep -v "^#" "$tmp/est.csv" | paste -d, "$tmp/frf.csv" - | awk -F, '/^#/ || /^freq/ { next }
    $1 != $4 { print "grids differ at " $1 " and " $4 > "/dev/stderr"; exit 2 }
    $9 >= 0.9 { n++; d = $5 - $2; if (d < 0) d = -d; if (d <= 2 * $6) w++ }
    END { printf "estimate: %d of %d bins with coherence >= 0.9 within 2 sd of the exact FRF\n", w, n > "/dev/stderr"; exit !(n >= 100 && w >= 0.9 * n) }' && ok || bad "estimate against the exact FRF"
expect "fit" 0 "$WCFIT" fit "$model" "$tmp/est.csv" --set cushion.k=110000 --set cushion.c=2700 --ci profile --format csv
for p in "cushion.k 183200" "cushion.c 1689"; do
    set -- $p
    lo=$(value "$tmp/out" "$1.ci2_lower") hi=$(value "$tmp/out" "$1.ci2_upper")
    awk -v lo="$lo" -v hi="$hi" -v t="$2" 'BEGIN { exit !(lo != "" && lo <= t && t <= hi) }' && ok || bad "$1: 95 % profile interval $lo .. $hi misses $2"
done
cr=$(value "$tmp/out" chi2_red)
awk -v c="$cr" 'BEGIN { exit !(c > 0.7 && c < 1.3) }' && ok || bad "chi2_red $cr"
wmag=$(awk -v lo="$(value "$tmp/out" cushion.c.ci2_lower)" -v hi="$(value "$tmp/out" cushion.c.ci2_upper)" 'BEGIN { print hi - lo }')
# magnitude and phase together: the phase pins c down
expect "fit both" 0 "$WCFIT" fit "$model" "$tmp/est.csv" --set cushion.k=110000 --set cushion.c=2700 --fit both --ci profile --format csv
[ "$(value "$tmp/out" fit)" = both ] && ok || bad "fit both: $(value "$tmp/out" fit)"
for p in "cushion.k 183200" "cushion.c 1689"; do
    set -- $p
    lo=$(value "$tmp/out" "$1.ci2_lower") hi=$(value "$tmp/out" "$1.ci2_upper")
    awk -v lo="$lo" -v hi="$hi" -v t="$2" 'BEGIN { exit !(lo != "" && lo <= t && t <= hi) }' && ok || bad "both: $1: 95 % profile interval $lo .. $hi misses $2"
done
awk -v lo="$(value "$tmp/out" cushion.c.ci2_lower)" -v hi="$(value "$tmp/out" cushion.c.ci2_upper)" -v w="$wmag" \
    'BEGIN { printf "fit: c 95 %% interval %.4g N s/m wide from |T|, %.4g with the phase\n", w, hi - lo > "/dev/stderr"; exit !(hi - lo < w / 5) }' && ok || bad "the phase does not narrow c's interval"
# what the rider feels: the recording against the prediction
expect "seat prediction" 0 "$WCFIT" seat "$model" --road C --speed 1 --duration 600
cp "$tmp/out" "$tmp/pred.csv"
expect "evaluate" 0 "$WCFIT" evaluate "$tmp/sim.csv" --seat seat --floor frame --format csv
v() { awk -F, -v c="$1" -v q="$2" '$2 == c && $3 == q { print $4; exit }' "$tmp/out"; }
close "$(v seat aw_ms2)" "$(value "$tmp/pred.csv" seat_wrms_ms2)" 3e-3 && ok || bad "seat a_w $(v seat aw_ms2), predicted $(value "$tmp/pred.csv" seat_wrms_ms2)"
close "$(v floor aw_ms2)" "$(value "$tmp/pred.csv" frame_wrms_ms2)" 3e-3 && ok || bad "frame a_w $(v floor aw_ms2), predicted $(value "$tmp/pred.csv" frame_wrms_ms2)"
close "$(v seat seat_percent)" "$(value "$tmp/pred.csv" seat_percent)" 5e-4 && ok || bad "SEAT $(v seat seat_percent), predicted $(value "$tmp/pred.csv" seat_percent)"
close "$(v seat vdv_ms175)" "$(value "$tmp/pred.csv" seat_vdv_ms175)" 3e-2 && ok || bad "seat VDV $(v seat vdv_ms175), Gaussian $(value "$tmp/pred.csv" seat_vdv_ms175)"
# refusals, each a clear message and exit 2
refuse() { # NAME MESSAGE-START CMD...
    name=$1 msg=$2; shift 2
    expect "$name" 2 "$@"
    grep -q "^wcfit: $msg" "$tmp/err" && ok || bad "$name: $(cat "$tmp/err")"
}
refuse "respond at no mass" "--at: no mass 'chassis'" "$WCFIT" respond "$model" --input "$tmp/sim.csv:frame" --at chassis
refuse "respond a wheel above the frame" "--select: 'front_tire' is tied to the ground other than through 'frame'" \
    "$WCFIT" respond "$model" --input "$tmp/sim.csv:frame" --at frame --select seat,front_tire
refuse "respond the driven mass" "--select: 'frame' is the driven mass" "$WCFIT" respond "$model" --input "$tmp/sim.csv:frame" --at frame --select frame
refuse "respond no channel" "$tmp/sim.csv: no channel 'floor'" "$WCFIT" respond "$model" --input "$tmp/sim.csv:floor"
refuse "respond which channel" "$tmp/sim.csv: 3 channels: say which" "$WCFIT" respond "$model" --input "$tmp/sim.csv"
awk 'NR <= 4 || NR % 3 == 0' "$tmp/road.csv" | sed 's/^# sample_rate_hz: 1000$/# sample_rate_hz: 333.333333333333/' | awk 'NR < 200004' >"$tmp/odd.csv"
# any length is one period now (its transform O(n log n): Bluestein's
# algorithm where the length has a large prime factor)
n_odd=$(grep -vc '^[#t]' "$tmp/odd.csv")
expect "respond periodic odd length" 0 "$WCFIT" respond "$model" --input "$tmp/odd.csv:acceleration_ms2" --periodic --select seat -o "$tmp/odd_out.csv"
[ "$(grep -vc '^[#t]' "$tmp/odd_out.csv")" = "$n_odd" ] && ok || bad "respond periodic odd length: $n_odd rows in, $(grep -vc '^[#t]' "$tmp/odd_out.csv") out"
refuse "road without class" "road: expected --road A..H --speed V --duration T" "$WCFIT" road --speed 1 --duration 10
refuse "road above Nyquist" "a road profile needs .* below the Nyquist frequency 50 Hz" "$WCFIT" road --road C --speed 1 --duration 10 --dt 0.01
finish

#!/bin/sh
# surfaces.sh: transient over surfaces with contact that can be lost
# (params/foam_contact.yaml): a kerb descent's static loads, forces, events
# and summary against the model's weights and the rows themselves, the
# frequency-domain note, and the refusals of bad surfaces, options and
# files (exit 2, FILE:LINE:COL, nothing written).
set -u
. "${top_srcdir:?}/tests/lib.sh"
model="$top_srcdir/params/foam_contact.yaml"
g=9.80665

expect "kerb descent" 0 "$WCFIT" transient "$model" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --events "$tmp/ev.csv"
cp "$tmp/out" "$tmp/rows.csv"
hdr "$tmp/rows.csv" | grep -q '^time_s,head_disp_m,head_acc_ms2,.*,rear_tire_acc_ms2,head_back_force_n,.*,cushion_force_n$' && ok || bad "rows header: $(hdr "$tmp/rows.csv" | cut -c1-200)"
col() { hdr "$1" | tr , '\n' | grep -n "^$2\$" | cut -d: -f1; }
# at rest: the tyres carry the whole chair and rider, the cushion what is above it
fr=$(col "$tmp/rows.csv" front_tire_ground_force_n) rr=$(col "$tmp/rows.csv" rear_tire_ground_force_n) cu=$(col "$tmp/rows.csv" cushion_force_n)
awk -F, -v f="$fr" -v r="$rr" -v c="$cu" -v g="$g" 'NR == 2 {
    t = 100.43 * g; s = 82.83 * g
    exit !(($f + $r - t) ^ 2 < (1e-9 * t) ^ 2 && ($c - s) ^ 2 < (1e-9 * s) ^ 2) }' "$tmp/rows.csv" && ok || bad "static loads: $(sed -n 2p "$tmp/rows.csv" | cut -d, -f"$fr,$rr,$cu")"
# the caster leaves the kerb's edge and lands; its force is 0 in the air
head -n 1 "$tmp/ev.csv" | grep -q '^time_s,link,event$' && ok || bad "events header"
lift=$(awk -F, '$2 == "front_tire_ground" && $3 == "lift-off" { print $1; exit }' "$tmp/ev.csv")
land=$(awk -F, '$2 == "front_tire_ground" && $3 == "touch-down" { print $1; exit }' "$tmp/ev.csv")
[ -n "$lift" ] && [ -n "$land" ] && ok || bad "caster events: $(cat "$tmp/ev.csv")"
awk -F, -v f="$fr" -v a="$lift" -v b="$land" 'NR > 1 && $1 > a + 1e-9 && $1 < b - 1e-9 && $f != 0 { exit 1 }' "$tmp/rows.csv" && ok || bad "a force in the air"
# it leaves after the edge: its centre is over the kerb at 0.0635 + 0.1 + 0.3048 m before
awk -v a="$lift" 'BEGIN { exit !(a > 0.4048 && a < 0.6) }' && ok || bad "lift-off at $lift s"
expect "kerb summary" 0 "$WCFIT" transient "$model" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --summary
cp "$tmp/out" "$tmp/sum.csv"
close "$(value "$tmp/sum.csv" seat_force_static_n)" "$(echo "82.83 * $g" | bc -l)" 1e-9 && ok || bad "seat static $(value "$tmp/sum.csv" seat_force_static_n)"
[ "$(value "$tmp/sum.csv" lift_offs)" = 1 ] && [ "$(value "$tmp/sum.csv" touch_downs)" = 1 ] && ok || bad "events in summary"
pk=$(awk -F, -v c="$cu" 'NR > 1 && (p == "" || $c > p) { p = $c } END { print p }' "$tmp/rows.csv")
close "$(value "$tmp/sum.csv" seat_force_peak_n)" "$pk" 1e-9 && close "$(value "$tmp/sum.csv" cushion_force_peak_n)" "$pk" 1e-9 && ok || bad "seat force peak $(value "$tmp/sum.csv" seat_force_peak_n) vs rows $pk"
for q in seat_dz_ms2 seat_wrms_ms2 seat_vdv_ms175 head_peak_acc_ms2 seat_force_rise_s; do
    awk -v v="$(value "$tmp/sum.csv" $q)" 'BEGIN { exit !(v + 0 > 0) }' && ok || bad "$q: '$(value "$tmp/sum.csv" $q)'"
done
expect "kerb summary json" 0 "$WCFIT" transient "$model" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --summary --format json
grep -q '"seat_dz_ms2"' "$tmp/out" && ok || bad "json: $(head -c 300 "$tmp/out")"
# each surface kind runs; a point follower (no radius) falls into a gap
for s in threshold:0.02:0.05 slats:0.0508:0.2032 slats:0.02:0.1:1 drum:1.0:0.05:3 kerb:0.03; do
    expect "surface $s" 0 "$WCFIT" transient "$model" --surface "$s" --speed 1 --wheelbase 0.4 --summary
done
printf '# source: a test profile\nx_m,height_m\n0,0\n0.5,0.01\n0.6,0\n' >"$tmp/prof.csv"
expect "surface file" 0 "$WCFIT" transient "$model" --surface "file:$tmp/prof.csv" --speed 1.5 --wheelbase 0.4 --summary
# the frequency domain: the model linearised about full contact, and it says so
expect "peaks of the contact model" 0 "$WCFIT" peaks "$model"
grep -q 'note: .*linearises it about full contact' "$tmp/err" && ok || bad "no note: $(cat "$tmp/err")"
cp "$tmp/out" "$tmp/p1"
expect "peaks of foam" 0 "$WCFIT" peaks "$top_srcdir/params/foam.yaml"
cmp -s "$tmp/p1" "$tmp/out" && ok || bad "the contact model's peaks differ from foam's"

# sweep --surface: each point's columns are transient --summary's with its values
A="--vary cushion.k=5e4:4e5:3:log --vary cushion.c=500:3000:2 --surface kerb:-0.05 --speed 1 --wheelbase 0.4"
expect "sweep over a kerb" 0 "$WCFIT" sweep "$model" $A --threads 2
cp "$tmp/out" "$tmp/sweep.csv"
grep -q '^# surface: kerb:-0.05 speed 1 wheelbase 0.4 .*; columns: seat_peak_acc_ms2 seat_wrms_ms2 seat_vdv_ms175 seat_dz_ms2 seat_force_peak_n lift_offs stop_closes airborne_s head_peak_acc_ms2' "$tmp/sweep.csv" && ok || bad "surface identity: $(grep '^# surface' "$tmp/sweep.csv" | cut -c1-200)"
for p in 0 4; do
    row=$(grep -v '^#' "$tmp/sweep.csv" | awk -F, -v p="$p" '$1 == p')
    k=$(echo "$row" | cut -d, -f2) c=$(echo "$row" | cut -d, -f3)
    expect "transient at point $p" 0 "$WCFIT" transient "$model" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --summary --set cushion.k="$k" --set cushion.c="$c"
    for q in seat_dz_ms2 seat_wrms_ms2 seat_force_peak_n head_peak_acc_ms2 lift_offs; do
        i=$(hdr "$tmp/sweep.csv" | tr , '\n' | grep -n "^$q\$" | cut -d: -f1)
        close "$(echo "$row" | cut -d, -f"$i")" "$(value "$tmp/out" $q)" 1e-12 && ok || bad "point $p $q: sweep $(echo "$row" | cut -d, -f"$i"), transient $(value "$tmp/out" $q)"
    done
done
expect "shard 0" 0 "$WCFIT" sweep "$model" $A --shard 0/2 -o "$tmp/s0.csv"
expect "shard 1" 0 "$WCFIT" sweep "$model" $A --shard 1/2 -o "$tmp/s1.csv"
expect "merge" 0 "$WCFIT" merge "$tmp/s0.csv" "$tmp/s1.csv"
[ "$(grep -v '^#' "$tmp/out")" = "$(grep -v '^#' "$tmp/sweep.csv")" ] && ok || bad "merged shards differ from the whole sweep"
expect "another surface's shard" 0 "$WCFIT" sweep "$model" --vary cushion.k=5e4:4e5:3:log --vary cushion.c=500:3000:2 --surface kerb:-0.06 --speed 1 --wheelbase 0.4 --shard 1/2 -o "$tmp/s1b.csv"
expect "merge refuses it" 2 "$WCFIT" merge "$tmp/s0.csv" "$tmp/s1b.csv"
grep -q "is another sweep than .*# surface: kerb:-0.06" "$tmp/err" && ok || bad "$(cat "$tmp/err")"
# the identity holds the contact keys: foam_contact is not foam
expect "identity of foam_contact" 0 "$WCFIT" sweep "$model" --vary cushion.k=5e4:4e5:3 --identity
grep '^# model:' "$tmp/out" >"$tmp/id1"
expect "identity of foam" 0 "$WCFIT" sweep "$top_srcdir/params/foam.yaml" --vary cushion.k=5e4:4e5:3 --identity
grep '^# model:' "$tmp/out" >"$tmp/id2"
cmp -s "$tmp/id1" "$tmp/id2" && bad "foam_contact's identity is foam's" || ok
expect "sweep --surface without speed" 2 "$WCFIT" sweep "$model" --vary cushion.k=5e4:4e5:3 --surface kerb:-0.05 --wheelbase 0.4
expect "sweep --events" 2 "$WCFIT" sweep "$model" --vary cushion.k=5e4:4e5:3 --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --events "$tmp/e.csv"
expect "sweep --dt without surface" 2 "$WCFIT" sweep "$model" --vary cushion.k=5e4:4e5:3 --dt 0.001

# a stop: it closes on the kerb, its force is in the cushion's
bm="$top_srcdir/tests/models/bottoming.yaml"
expect "bottoming cushion" 0 "$WCFIT" transient "$bm" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --summary --events "$tmp/evb.csv"
awk -v v="$(value "$tmp/out" stop_closes)" 'BEGIN { exit !(v >= 1) }' && ok || bad "the stop never closed"
grep -q '^[0-9.e-]*,cushion,stop-closes$' "$tmp/evb.csv" && grep -q '^[0-9.e-]*,cushion,stop-opens$' "$tmp/evb.csv" && ok || bad "stop events: $(cat "$tmp/evb.csv")"
awk -v v="$(value "$tmp/out" cushion_compression_peak_mm)" 'BEGIN { exit !(v > 0.5) }' && ok || bad "compression $(value "$tmp/out" cushion_compression_peak_mm) mm with the stop closed"
# the stop and the wheels as paths: --set, a sweep of the gap, refusals
expect "a wider gap" 0 "$WCFIT" transient "$bm" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --duration 1.2 --summary --set cushion.stop_gap=0.01
[ "$(value "$tmp/out" stop_closes)" = 0 ] && ok || bad "a 1 cm gap still closed"
expect "sweep of the gap" 0 "$WCFIT" sweep "$bm" --vary cushion.stop_gap=0.0002:0.002:3 --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --duration 1.2
i=$(hdr "$tmp/out" | tr , '\n' | grep -n '^stop_closes$' | cut -d: -f1)
grep -v '^#' "$tmp/out" | awk -F, -v i="$i" 'NR > 1 { if (NR > 2 && $i > last) exit 1; last = $i } END { exit !(last == 0) }' && ok || bad "stop closures over the gap: $(grep -v '^#' "$tmp/out" | cut -d, -f2,"$i")"
expect "a point-follower caster" 0 "$WCFIT" transient "$model" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --duration 1 --summary --set front_tire_ground.radius=0
for bad in cushion.stop_gap=-1 pelvis_seat.stop_k=1e6 cushion.radius=0.1 front_tire_ground.radius=2; do
    expect "--set $bad" 2 "$WCFIT" transient "$bm" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --summary --set "$bad"
done
expect "fit of a stop" 2 "$WCFIT" fit "$bm" "$top_srcdir/data/garcia_mendez.csv" --param cushion.stop_gap
grep -q 'does not change a frequency response' "$tmp/err" && ok || bad "$(cat "$tmp/err")"
# design: the dose of a kerb descent without bottoming, within a static deflection
expect "design over a kerb" 0 "$WCFIT" design "$bm" --param cushion.k=2e4:4e5:log --param cushion.c=200:4000:log --minimize seat_dz_ms2 --constraint "cushion_compression_peak_mm<=0.5" --constraint "cushion_deflection_mm<=10" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --duration 1.5 --starts 1 --format csv
cp "$tmp/out" "$tmp/design.csv"
[ "$(value "$tmp/design.csv" feasible)" = 1 ] && [ "$(value "$tmp/design.csv" method)" = simplex ] && ok || bad "design: $(cat "$tmp/design.csv")"
k=$(value "$tmp/design.csv" cushion.k) c=$(value "$tmp/design.csv" cushion.c)
expect "transient at the optimum" 0 "$WCFIT" transient "$bm" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --duration 1.5 --summary --set cushion.k="$k" --set cushion.c="$c"
close "$(value "$tmp/design.csv" objective_value)" "$(value "$tmp/out" seat_dz_ms2)" 1e-9 && ok || bad "design's dose $(value "$tmp/design.csv" objective_value), transient's $(value "$tmp/out" seat_dz_ms2)"
close "$(value "$tmp/design.csv" constraint:cushion_compression_peak_mm)" "$(value "$tmp/out" cushion_compression_peak_mm)" 1e-9 && ok || bad "design's compression"
expect "surface quantity without a surface" 2 "$WCFIT" design "$bm" --param cushion.k=2e4:4e5 --minimize seat_dz_ms2
grep -q 'need a surface' "$tmp/err" && ok || bad "$(cat "$tmp/err")"

# a start past every feature: 2 s of level road, no response
expect "start past the surface" 0 "$WCFIT" transient "$model" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --start 50 --summary
# (settled on the kerb's lower level to the rounding of the static solve)
[ "$(value "$tmp/out" duration_s)" = 2 ] && awk -v a="$(value "$tmp/out" seat_peak_acc_ms2)" 'BEGIN { exit !(a < 1e-6) }' && ok || bad "past the surface: $(head -4 "$tmp/out")"
expect "a step too long for Wk" 2 "$WCFIT" transient "$model" --surface kerb:-0.05 --speed 1 --wheelbase 0.4 --dt 0.1 --summary
grep -q 'too long for weighting Wk' "$tmp/err" && ok || bad "$(cat "$tmp/err")"

# refusals, and nothing written
rm -f "$tmp/none.csv" "$tmp/ev2.csv"
expect "no speed" 2 "$WCFIT" transient "$model" --surface kerb:-0.05 -o "$tmp/none.csv"
grep -q -- '--surface needs --speed' "$tmp/err" && ok || bad "$(cat "$tmp/err")"
expect "no wheelbase" 2 "$WCFIT" transient "$model" --surface kerb:-0.05 --speed 1 -o "$tmp/none.csv"
grep -q 'rear wheels (input: rear): give --wheelbase' "$tmp/err" && ok || bad "$(cat "$tmp/err")"
expect "input and surface" 2 "$WCFIT" transient "$model" --surface kerb:-0.05 --input step:0.01 --duration 1 --speed 1
expect "start with input" 2 "$WCFIT" transient "$model" --input step:0.01 --duration 1 --start 0
expect "events on a linear model" 2 "$WCFIT" transient "$top_srcdir/params/foam.yaml" --input step:0.01 --duration 1 --events "$tmp/ev2.csv"
for s in kerb kerb:0 kerb:x slats:0.3:0.2 drum:1 moon:1 'file:'; do
    expect "surface $s" 2 "$WCFIT" transient "$model" --surface "$s" --speed 1 --wheelbase 0.4 -o "$tmp/none.csv"
    grep -q '^wcfit: --surface: ' "$tmp/err" && ok || bad "$s: $(cat "$tmp/err")"
done
printf 'x_m,height_m\n0,0\n0.5,abc\n' >"$tmp/bad.csv"
expect "bad profile" 2 "$WCFIT" transient "$model" --surface "file:$tmp/bad.csv" --speed 1 --wheelbase 0.4 -o "$tmp/none.csv"
grep -q 'bad.csv:3:' "$tmp/err" && ok || bad "$(cat "$tmp/err")"
printf 'x_m,height_m\n0,0\n0.5,0.01\n0.4,0\n' >"$tmp/back.csv"
expect "profile going back" 2 "$WCFIT" transient "$model" --surface "file:$tmp/back.csv" --speed 1 --wheelbase 0.4 -o "$tmp/none.csv"
grep -q 'back.csv:4:1: distances must increase' "$tmp/err" && ok || bad "$(cat "$tmp/err")"
ls "$tmp"/none.csv* "$tmp"/ev2.csv* >/dev/null 2>&1 && bad "a refused run wrote $(ls "$tmp"/none.csv* "$tmp"/ev2.csv*)" || ok
# a model file's contact keys
printf 'masses: [{name: a, m: 1}]\nlinks: [{name: t, between: [a, ground], k: 1e4, contact: unilateral, stop: {gap: 0.01, k: -1}}]\n' >"$tmp/badstop.yaml"
expect "bad stop" 2 "$WCFIT" transient "$tmp/badstop.yaml" --input step:0.01 --duration 1
grep -q "badstop.yaml:2:.*: a stop's k must be" "$tmp/err" && ok || bad "$(cat "$tmp/err")"
finish

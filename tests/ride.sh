#!/bin/sh
# ride.sh: whole-command tests of wcfit weighting, seat and transient.
set -u
. "${top_srcdir:?}/tests/lib.sh"
model="$top_srcdir/params/foam.yaml"

# weighting: ISO 2631-1 Table 3, Wk at 1, 4, 8 Hz: 0.482, 0.967, 1.036
expect "weighting" 0 "$WCFIT" weighting Wk --freq 1,4,8
[ "$(head -n 1 "$tmp/out")" = "freq_hz,weight" ] && ok || bad "weighting header"
near "$(value "$tmp/out" 1)" 0.482 0.001 && ok || bad "Wk(1 Hz): $(value "$tmp/out" 1)"
near "$(value "$tmp/out" 4)" 0.967 0.001 && ok || bad "Wk(4 Hz)"
near "$(value "$tmp/out" 8)" 1.036 0.001 && ok || bad "Wk(8 Hz)"
expect "weighting Wd" 0 "$WCFIT" weighting Wd --freq 1 --format table
expect "weighting unknown" 2 "$WCFIT" weighting Wq --freq 1
expect "weighting no freq" 2 "$WCFIT" weighting Wk
expect "weighting bad freq" 2 "$WCFIT" weighting Wk --freq 1,x

# seat on ISO 8608 roads: SEAT does not depend on the class, r.m.s. doubles
expect "seat B" 0 "$WCFIT" seat "$model" --road B --speed 1.5
cp "$tmp/out" "$tmp/b.csv"
for q in seat_percent seat_wrms_ms2 frame_wrms_ms2 seat_vdv_ms175 head_wrms_ms2 torso_vdv_ms175; do
    [ -n "$(value "$tmp/b.csv" $q)" ] && ok || bad "seat row $q missing"
done
expect "seat C" 0 "$WCFIT" seat "$model" --road C --speed 1.5
near "$(value "$tmp/out" seat_percent)" "$(value "$tmp/b.csv" seat_percent)" 1e-6 && ok || bad "SEAT depends on the road class"
awk -v b="$(value "$tmp/b.csv" seat_wrms_ms2)" -v c="$(value "$tmp/out" seat_wrms_ms2)" 'BEGIN { exit !(c / b > 1.9999999 && c / b < 2.0000001) }' && ok || bad "class C r.m.s. is not twice class B's"
# two wheels on one track: a vanishing wheelbase is the single input, a
# real one (the rear wheel 0.4 s later) changes the seat's r.m.s.
one=$(value "$tmp/out" seat_wrms_ms2) # class C, one input
expect "seat wheelbase" 0 "$WCFIT" seat "$model" --road C --speed 1.5 --wheelbase 0.6
wb=$(value "$tmp/out" seat_wrms_ms2)
expect "seat wheelbase 1e-9" 0 "$WCFIT" seat "$model" --road C --speed 1.5 --wheelbase 1e-9
close "$(value "$tmp/out" seat_wrms_ms2)" "$one" 1e-6 && ok || bad "a 1e-9 m wheelbase is not the single input: $(value "$tmp/out" seat_wrms_ms2) vs $one"
awk -v a="$wb" -v b="$one" 'BEGIN { d = a / b - 1; if (d < 0) d = -d; exit !(d > 0.01) }' && ok || bad "the wheelbase changed nothing: $wb vs $one"
# unweighted: the input's weighted r.m.s. is its plain r.m.s.
expect "seat unweighted" 0 "$WCFIT" seat "$model" --road C --speed 1.5 --weighting none
close "$(value "$tmp/out" input_wrms_ms2)" "$(value "$tmp/out" input_rms_ms2)" 1e-12 && ok || bad "unweighted input: $(value "$tmp/out" input_wrms_ms2) vs $(value "$tmp/out" input_rms_ms2)"
# a measured PSD: class C at 1.5 m/s written as a displacement PSD
awk 'BEGIN { print "# quantity: displacement"; for (i = 0; i <= 400; i++) { f = 0.4 * exp(i / 400 * log(100 / 0.4)); n = f / 1.5; print f "," 256e-6 * (0.1 / n)^2 / 1.5 } }' >"$tmp/psd.csv"
expect "seat psd" 0 "$WCFIT" seat "$model" --psd "$tmp/psd.csv"
near "$(value "$tmp/out" seat_percent)" "$(value "$tmp/b.csv" seat_percent)" 0.05 && ok || bad "PSD-file SEAT differs from the road's: $(value "$tmp/out" seat_percent)"
expect "seat no input" 2 "$WCFIT" seat "$model"
expect "seat no speed" 2 "$WCFIT" seat "$model" --road C
expect "seat bad road" 2 "$WCFIT" seat "$model" --road Z --speed 1
expect "seat bad psd" 2 "$WCFIT" seat "$model" --psd "$top_srcdir/params/foam.yaml"
expect "seat wheelbase without speed" 2 "$WCFIT" seat "$model" --psd "$tmp/psd.csv" --wheelbase 0.5
grep -q -- '--wheelbase needs --speed' "$tmp/err" && ok || bad "wheelbase message: $(cat "$tmp/err")"
sed 's/# quantity: displacement/# quantity: velocity/' "$tmp/psd.csv" >"$tmp/psd_bad.csv"
expect "seat bad quantity" 2 "$WCFIT" seat "$model" --psd "$tmp/psd_bad.csv"
grep -q "unknown quantity 'velocity' (expected acceleration or displacement)" "$tmp/err" && ok || bad "quantity message: $(cat "$tmp/err")"
expect "seat unknown weighting" 2 "$WCFIT" seat "$model" --road C --speed 1 --weighting Wz
# a body mass equal to the occupant's own (81.33 kg, Table 1) changes
# nothing; 110 kg changes the seat's r.m.s.
expect "seat body mass" 0 "$WCFIT" seat "$model" --road C --speed 1.5 --set occupant.body_mass=110
heavy=$(value "$tmp/out" seat_wrms_ms2)
base=$one
expect "seat own body mass" 0 "$WCFIT" seat "$model" --road C --speed 1.5 --set occupant.body_mass=81.33
close "$(value "$tmp/out" seat_wrms_ms2)" "$base" 1e-12 && ok || bad "the occupant's own body mass moved the seat r.m.s."
awk -v a="$heavy" -v b="$base" 'BEGIN { d = a / b - 1; if (d < 0) d = -d; exit !(d > 0.005) }' && ok || bad "110 kg changed nothing: $heavy vs $base"

# transient: a kerb drop settles at the drop; summary; bump
expect "transient step" 0 "$WCFIT" transient "$model" --input step:-0.05 --duration 20 --dt 0.01
head -n 1 "$tmp/out" | grep -q '^time_s,head_disp_m,head_acc_ms2,back_disp_m' && ok || bad "transient header"
[ "$(wc -l <"$tmp/out")" -eq 2002 ] && ok || bad "transient rows: $(wc -l <"$tmp/out")"
tail -n 1 "$tmp/out" | awk -F, '{ for (i = 2; i <= NF; i += 2) if ($i < -0.0500001 || $i > -0.0499999) exit 1 }' && ok || bad "did not settle at -0.05"
expect "transient bump summary" 0 "$WCFIT" transient "$model" --input halfsine:0.02:0.1 --duration 3 --summary --wheelbase 0.5 --speed 1.5
cp "$tmp/out" "$tmp/summary.csv"
head -n 1 "$tmp/summary.csv" | grep -q '^quantity,value$' && ok || bad "summary header"
# the seat's 5 values, the run's 4 (no forces in a linear run, no contact:
# no airborne_s) and every mass's 7 (MTVV: 3 s is long enough), less the 5 of
# the mass called seat that are the seat's
[ "$(wc -l <"$tmp/summary.csv")" -eq $((1 + 5 + 4 + 11 * 7 - 5)) ] && ok || bad "summary rows: $(wc -l <"$tmp/summary.csv")"
[ "$(cut -d, -f1 "$tmp/summary.csv" | sort | uniq -d)" = "" ] && ok || bad "a value named twice"
expect "transient bump rows" 0 "$WCFIT" transient "$model" --input halfsine:0.02:0.1 --duration 3 --wheelbase 0.5 --speed 1.5
# the peaks are the rows' largest |acceleration| and |displacement|, at their times
for m in head pelvis seat frame; do
    col=$(head -n 1 "$tmp/out" | tr , '\n' | grep -n "^${m}_acc_ms2$" | cut -d: -f1)
    peak=$(awk -F, -v c="$col" 'NR > 1 { a = $c < 0 ? -$c : $c; if (a > p) { p = a; t = $1 } } END { printf "%.12g %.12g", p, t }' "$tmp/out")
    close "$(value "$tmp/summary.csv" ${m}_peak_acc_ms2)" "${peak% *}" 1e-9 && ok || bad "$m peak: $(value "$tmp/summary.csv" ${m}_peak_acc_ms2) vs rows ${peak% *}"
    close "$(value "$tmp/summary.csv" ${m}_peak_acc_at_s)" "${peak#* }" 1e-12 && ok || bad "$m peak time"
done
# the weighted values are evaluate's of the same rows (Wk, no offset in a response from rest)
cut -d, -f1,"$(head -n 1 "$tmp/out" | tr , '\n' | grep -n '^seat_acc_ms2$' | cut -d: -f1)" "$tmp/out" >"$tmp/seat_rec.csv"
expect "evaluate the seat's rows" 0 "$WCFIT" evaluate "$tmp/seat_rec.csv" --channel seat_acc_ms2 --format csv --shocks
for q in wrms_ms2:aw_ms2 vdv_ms175:vdv_ms175 mtvv_ms2:mtvv_ms2 dz_ms2:dz_ms2; do
    ours=$(value "$tmp/summary.csv" "seat_${q%%:*}")
    theirs=$(grep ",${q#*:}," "$tmp/out" | head -n 1 | awk -F, '{ print $NF }')
    close "$ours" "$theirs" 1e-6 && ok || bad "seat ${q%%:*}: $ours, evaluate $theirs"
done
printf 'time_s,displacement_m\n0,0\n0.05,0.01\n0.1,0\n' >"$tmp/profile.csv"
expect "transient file" 0 "$WCFIT" transient "$model" --input "file:$tmp/profile.csv" --duration 1
expect "transient wheelbase without speed" 2 "$WCFIT" transient "$model" --input step:0.01 --duration 1 --wheelbase 0.5
expect "transient bad input" 2 "$WCFIT" transient "$model" --input bump:1 --duration 1
expect "transient no duration" 2 "$WCFIT" transient "$model" --input step:0.01
expect "transient bad dt" 2 "$WCFIT" transient "$model" --input step:0.01 --duration 1 --dt 0
printf 'time_s,displacement_m\n0,0\n0,0.01\n' >"$tmp/bad_profile.csv"
expect "transient bad profile" 2 "$WCFIT" transient "$model" --input "file:$tmp/bad_profile.csv" --duration 1
grep -q 'bad_profile.csv:3:1: times must increase' "$tmp/err" && ok || bad "profile message: $(cat "$tmp/err")"

finish

#!/bin/sh
# shocks.sh: evaluate --shocks, ISO 2631-5:2018: the dose Dz of three
# half-sine bumps on 1 g against a time-domain integration of Formula (1)
# and the conditioning filters by scipy.signal.lsim (tests/shock_ref.py),
# the daily dose and Annex C in closed form, CSV and JSON; the ISO 2631-1
# Annex B caution zone in closed form for a sinusoid; and the refusals.
# Skipped (77) without python3-scipy, unless WCFIT_REQUIRE_SCIPY=1.
set -u
. "${top_srcdir:?}/tests/lib.sh"
py=/usr/bin/python3
need python3-scipy "${WCFIT_REQUIRE_SCIPY:-0}" "$py" -c 'import scipy'
ref="$top_srcdir/tests/shock_ref.py"
"$py" "$ref" make "$tmp/bumps.csv" || bad "shock_ref.py make"
set -- $("$py" "$ref" dz "$tmp/bumps.csv")
ref_dz=$1 ref_n=$2
expect "evaluate --shocks" 0 "$WCFIT" evaluate "$tmp/bumps.csv" --channel seat --shocks --format csv
dz=$(awk -F, '$3 == "dz_ms2" { print $4 }' "$tmp/out") np=$(awk -F, '$3 == "shock_peaks" { print $4 }' "$tmp/out")
close "$dz" "$ref_dz" 1e-3 && [ "$np" = "$ref_n" ] && ok || bad "Dz $dz ($np peaks), scipy $ref_dz ($ref_n)"
# the day: Dzd = Dz (t_d / t_m)^(1/6); Annex C: Sd = m_z Dzd, R for 10 years
# from 30 at 200 days, P = 1 - exp(-(R/alpha)^beta)
expect "Annex C" 0 "$WCFIT" evaluate "$tmp/bumps.csv" --channel seat --shocks --daily-hours 2 --sex female --start-age 30 --years 10 --days-per-year 200 --format csv
v() { awk -F, -v q="$1" '$3 == q { print $4 }' "$tmp/out"; }
awk -v dz="$(v dz_ms2)" -v dzd="$(v dzd_ms2)" -v sd="$(v sd_mpa)" -v r="$(v r_factor)" -v p="$(v risk)" 'BEGIN {
    e = dz * (7200 / 4) ^ (1 / 6); if ((dzd - e) ^ 2 > (1e-10 * e) ^ 2) exit 1
    if ((sd - 0.025 * dzd) ^ 2 > (1e-10 * sd) ^ 2) exit 1
    s = 0; for (i = 0; i < 10; i++) s += (sd * 200 ^ (1 / 6) / (6.75 - 0.039 * (30 + i) - 0.025 * 9.81)) ^ 6
    er = s ^ (1 / 6); if ((r - er) ^ 2 > (1e-9 * er) ^ 2) exit 1
    ep = 1 - exp(-(r / 0.959) ^ 3.709); if ((p - ep) ^ 2 > 1e-20) exit 1 }' && ok || bad "Annex C: $(grep -E 'dz|sd_|r_f|risk' "$tmp/out")"
expect "Annex C, table" 0 "$WCFIT" evaluate "$tmp/bumps.csv" --channel seat --shocks --sex male
grep -q "^seat: ISO 2631-5 dose Dz .* over $ref_n response peaks" "$tmp/out" && grep -q "Annex C (male): daily compressive stress Sd" "$tmp/out" && ok || bad "table: $(cat "$tmp/out")"
expect "JSON" 0 "$WCFIT" evaluate "$tmp/bumps.csv" --channel seat --shocks --daily-hours 2 --format json
"$py" -c "
import json, sys
rows = [json.loads(l) for l in open('$tmp/out') if l.strip()]
text = open('$tmp/out').read()
sys.exit(not ('\"dz_ms2\"' in text and '\"caution_zone_vdv\"' in text))
" && ok || bad "json: $(head -c 300 "$tmp/out")"
# a peak beyond the standard's scope (137.3 m/s^2) is said
awk 'NR <= 2 { print; next } NR == 1003 { print $1 + 200; next } { print }' "$tmp/bumps.csv" >"$tmp/big.csv"
expect "beyond the scope" 0 "$WCFIT" evaluate "$tmp/big.csv" --channel seat --shocks
grep -q "beyond ISO 2631-5's scope (137.3 m/s^2, 14 g)" "$tmp/out" && ok || bad "scope: $(cat "$tmp/out")"
# ISO 2631-1 Annex B: a 4 Hz sinusoid of a_w 0.6 m/s^2 (|Wk(4)| known) for
# 8 h is in the r.m.s. zone; its daily VDV, a_w (3 T/8)^(1/4) scaled by
# (8 h / T)^(1/4), is above 17 for 8 h, the zone's verdicts as said
wk=$("$WCFIT" weighting Wk --freq 4 --format csv | awk -F, 'NR == 2 { print $2 }')
awk -v a="$wk" 'BEGIN { print "# sample_rate_hz: 500"; print "seat"; A = 0.6 * sqrt(2) / a
    for (i = 0; i < 60000; i++) { t = i / 500; printf "%.17g\n", (t < 2 ? t / 2 : 1) * A * sin(2 * 3.141592653589793 * 4 * t) } }' >"$tmp/s4.csv"
expect "caution zone" 0 "$WCFIT" evaluate "$tmp/s4.csv" --channel seat --daily-hours 8 --format csv
aw=$(v aw_ms2) vdv=$(v vdv_ms175) dv=$(v daily_vdv_ms175)
awk -v vdv="$vdv" -v dv="$dv" 'BEGIN { e = vdv * (28800 / 120) ^ 0.25; exit !((dv - e) ^ 2 < (1e-10 * e) ^ 2) }' &&
    [ "$(v caution_zone_rms)" = in ] && [ "$(v caution_zone_vdv)" = "$(awk -v d="$dv" 'BEGIN { print d < 8.5 ? "below" : d <= 17 ? "in" : "above" }')" ] &&
    close "$aw" 0.6 0.01 && ok || bad "caution zone: a_w $aw, daily VDV $dv, $(grep caution "$tmp/out")"
expect "caution zone, table" 0 "$WCFIT" evaluate "$tmp/s4.csv" --channel seat --daily-hours 8
grep -q "ISO 2631-1 Annex B health guidance caution zone (informative, for 8 h a day): r.m.s. method .* against 0.45..0.9: in the zone" "$tmp/out" && ok || bad "zone table: $(cat "$tmp/out")"
# Formula (5): two conditions (the bumps, and the big one), 2 h and 0.5 h a
# day: Dzd = (Dz1^6 td1/tm1 + Dz2^6 td2/tm2)^(1/6) of the runs' own doses
expect "two conditions" 0 "$WCFIT" evaluate "$tmp/bumps.csv" "$tmp/big.csv" --channel seat --shocks --condition-hours 2,0.5 --sex male --format csv
d1=$(awk -F, -v f="$tmp/bumps.csv" '$1 == f && $3 == "dz_ms2" { print $4 }' "$tmp/out")
d2=$(awk -F, -v f="$tmp/big.csv" '$1 == f && $3 == "dz_ms2" { print $4 }' "$tmp/out")
t1=$(awk -F, -v f="$tmp/bumps.csv" '$1 == f && $3 == "duration_s" { print $4 }' "$tmp/out")
t2=$(awk -F, -v f="$tmp/big.csv" '$1 == f && $3 == "duration_s" { print $4 }' "$tmp/out")
all=$(awk -F, '$1 == "all" && $3 == "dzd_ms2" { print $4 }' "$tmp/out")
sd=$(awk -F, '$1 == "all" && $3 == "sd_mpa" { print $4 }' "$tmp/out")
awk -v a="$d1" -v b="$d2" -v s="$t1" -v t="$t2" -v all="$all" -v sd="$sd" 'BEGIN {
    e = (a ^ 6 * 7200 / s + b ^ 6 * 1800 / t) ^ (1 / 6)
    exit !((all - e) ^ 2 < (1e-9 * e) ^ 2 && (sd - 0.029 * all) ^ 2 < (1e-9 * sd) ^ 2) }' && ok || bad "Formula (5): $all from $d1 ($t1 s), $d2 ($t2 s); Sd $sd"
expect "conditions, one short" 2 "$WCFIT" evaluate "$tmp/bumps.csv" "$tmp/big.csv" --channel seat --shocks --condition-hours 2
grep -q -- "--condition-hours: 1 times for 2 recordings" "$tmp/err" && ok || bad "$(cat "$tmp/err")"
expect "conditions over a day" 2 "$WCFIT" evaluate "$tmp/bumps.csv" "$tmp/big.csv" --channel seat --shocks --condition-hours 20,5
expect "conditions without shocks" 2 "$WCFIT" evaluate "$tmp/bumps.csv" --channel seat --condition-hours 2
expect "conditions and daily hours" 2 "$WCFIT" evaluate "$tmp/bumps.csv" --channel seat --shocks --condition-hours 2 --daily-hours 2
# refusals
expect "Annex C without --shocks" 2 "$WCFIT" evaluate "$tmp/bumps.csv" --channel seat --sex male
grep -q "are for ISO 2631-5's Annex C: give --shocks" "$tmp/err" && ok || bad "$(cat "$tmp/err")"
expect "part of Annex C" 2 "$WCFIT" evaluate "$tmp/bumps.csv" --channel seat --shocks --sex male --years 10
grep -q "Annex C's risk needs all of --sex, --start-age, --years and --days-per-year" "$tmp/err" && ok || bad "$(cat "$tmp/err")"
expect "--shocks with SEAT" 2 "$WCFIT" evaluate "$tmp/bumps.csv" --seat seat --floor seat --shocks
expect "--sex other" 2 "$WCFIT" evaluate "$tmp/bumps.csv" --channel seat --shocks --sex other
expect "ages past the model" 2 "$WCFIT" evaluate "$tmp/bumps.csv" --channel seat --shocks --sex male --start-age 90 --years 80 --days-per-year 200
grep -q "Annex C's strength model does not reach those ages" "$tmp/err" && ok || bad "ages: $(cat "$tmp/err")"
finish

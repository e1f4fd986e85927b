#!/bin/sh
# fit.sh: whole-command tests of wcfit fit: the README's main job, curve
# fits to data the model made, formats, --write-model, non-convergence.
set -u
. "${top_srcdir:?}/tests/lib.sh"
model="$top_srcdir/params/foam.yaml"
gm="$top_srcdir/data/garcia_mendez.csv"

# value FILE QUANTITY: the value column of a fit CSV row
# close A B REL: |A - B| <= REL |B|

# The main job: the published peak (1.18 at 3.16 Hz) is out of the
# cushion's reach; a finding, exit 0, naming the parameters that reach it.
expect "main job" 0 "$WCFIT" "$model" "$gm"
grep -q '^verdict: the measured peak (1.18 at 3.16 Hz) is out of reach' "$tmp/out" && ok || bad "main job verdict: $(grep verdict "$tmp/out")"
grep -q '^  pelvis_seat.k ' "$tmp/out" && ok || bad "main job does not name pelvis_seat.k"
grep -q '^bounds:  cushion.k 1000 .. 1e+07 (default)' "$tmp/out" && ok || bad "default bounds not stated"
grep -q 'warning: cushion.c is at its lower bound' "$tmp/out" && ok || bad "bound warning missing"
# the reach screen gives the same report on one thread as on the default
expect "main job, one thread" 0 "$WCFIT" "$model" "$gm" --threads 1
cp "$tmp/out" "$tmp/one.txt"
expect "main job, three threads" 0 "$WCFIT" "$model" "$gm" --threads 3
cmp -s "$tmp/out" "$tmp/one.txt" && ok || bad "--threads changed the main job's report"
expect "main job csv" 0 "$WCFIT" fit "$model" "$gm" --format csv --no-screen
[ "$(cut -d, -f1 "$tmp/out" | tr '\n' ' ')" = "quantity model data observable kind method measured_numbers free_parameters cushion.k cushion.k.start cushion.k.lower cushion.k.upper cushion.k.at_bound cushion.k.identifiable cushion.c cushion.c.start cushion.c.lower cushion.c.upper cushion.c.at_bound cushion.c.identifiable measured_peak_freq_hz measured_peak peak_freq_hz_before peak_before peak_freq_hz peak reached iterations function_evaluations jacobian_evaluations converged stopped warning warning verdict " ] && ok || bad "fit csv rows: $(cut -d, -f1 "$tmp/out" | tr '\n' ' ')"
[ "$(value "$tmp/out" reached)" = 0 ] && ok || bad "reached should be 0"
awk -F, '$1 == "peak_freq_hz" { exit !($2 > 2.0 && $2 < 2.4) }' "$tmp/out" && ok || bad "closest peak frequency"
# reaching it with k7 added, as the screen says
expect "main job + pelvis_seat.k" 0 "$WCFIT" fit "$model" "$gm" --param cushion.k --param cushion.c --param pelvis_seat.k --format csv
[ "$(value "$tmp/out" reached)" = 1 ] && ok || bad "with pelvis_seat.k the peak should be reached"
close "$(value "$tmp/out" peak_freq_hz)" 3.16 0.005 && ok || bad "reached peak frequency"

# A curve the model makes with cushion k = 6e4, c = 900 (30 log-spaced
# points), as WebPlotDigitizer would export it: no header.
"$WCFIT" frf "$model" --set cushion.k=6e4 --set cushion.c=900 --points 30 --log |
    awk -F, 'NR > 1 { print $1 "," $24 }' >"$tmp/curve.csv"
[ "$(wc -l <"$tmp/curve.csv")" -eq 30 ] && ok || bad "synthetic curve"
expect "curve fit" 0 "$WCFIT" fit "$model" "$tmp/curve.csv" --format csv
close "$(value "$tmp/out" cushion.k)" 6e4 1e-6 && ok || bad "cushion.k: $(value "$tmp/out" cushion.k)"
close "$(value "$tmp/out" cushion.c)" 900 1e-6 && ok || bad "cushion.c: $(value "$tmp/out" cushion.c)"
close "$(value "$tmp/out" epsilon)" 1 1e-9 && ok || bad "epsilon: $(value "$tmp/out" epsilon)"
close "$(value "$tmp/out" r2)" 1 1e-9 && ok || bad "r2: $(value "$tmp/out" r2)"
expect "curve fit table" 0 "$WCFIT" "$model" "$tmp/curve.csv"
grep -q '^epsilon (eq. 36) ' "$tmp/out" && ok || bad "table has no epsilon row"
grep -q '^correlation ' "$tmp/out" && ok || bad "table has no correlation matrix"
grep -q '^verdict: fitted; epsilon 100.0 %' "$tmp/out" && ok || bad "curve verdict: $(grep verdict "$tmp/out")"
for m in lmaccel dogleg; do
    expect "curve fit $m" 0 "$WCFIT" fit "$model" "$tmp/curve.csv" --format csv --method "$m"
    close "$(value "$tmp/out" cushion.k)" 6e4 1e-5 && ok || bad "$m cushion.k: $(value "$tmp/out" cushion.k)"
done

# JSON parses and carries the same numbers
expect "json" 0 "$WCFIT" fit "$model" "$tmp/curve.csv" --format json
if command -v python3 >/dev/null 2>&1; then
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert abs(d["parameters"][0]["value"]/6e4-1) < 1e-6; assert d["converged"]' "$tmp/out" && ok || bad "json content"
fi

# --write-model writes a model that reads back to the fitted numbers
expect "write-model" 0 "$WCFIT" fit "$model" "$tmp/curve.csv" --format csv --write-model "$tmp/fitted.yaml"
k_fit=$(value "$tmp/out" cushion.k)
grep -q '^# fitted: cushion.k = ' "$tmp/fitted.yaml" && ok || bad "fitted model header"
expect "fitted model scores epsilon 1" 0 "$WCFIT" fit "$tmp/fitted.yaml" "$tmp/curve.csv" --format csv --max-iter 5
close "$(value "$tmp/out" cushion.k)" "$k_fit" 1e-9 && ok || bad "refit from written model moved: $(value "$tmp/out" cushion.k) vs $k_fit"
expect "fitted model peaks" 0 "$WCFIT" peaks "$tmp/fitted.yaml" --format csv
# numbers as the shortest decimals that read back exactly (6.94, not
# 6.9400000000000004), and the fitted k to its last digit
grep -q '{name: back, m: 6.94, group: occupant}' "$tmp/fitted.yaml" && ok || bad "shortest numbers: $(grep back "$tmp/fitted.yaml")"
grep -q '^ground: {amplitude: 0.005}' "$tmp/fitted.yaml" && ok || bad "amplitude: $(grep ground "$tmp/fitted.yaml")"
kw=$(awk -F'k: ' '/name: cushion,/ { split($2, a, ","); print a[1] }' "$tmp/fitted.yaml")
awk -v a="$kw" -v b="$k_fit" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d <= 1e-11 * b) }' && ok || bad "written cushion.k $kw vs $k_fit"

# it did not converge: report printed, exit 1; -o still written
expect "no convergence" 1 "$WCFIT" fit "$model" "$tmp/curve.csv" --max-iter 1 -o "$tmp/report.txt"
grep -q 'the fit did not converge' "$tmp/err" && ok || bad "no-convergence message: $(cat "$tmp/err")"
grep -q '^warning: the fit did not converge (iteration limit reached)' "$tmp/report.txt" && ok || bad "no-convergence report"

# weighted data (sd column) and --observable naming a mass
"$WCFIT" frf "$model" --set cushion.k=6e4 --points 20 --log |
    awk -F, 'BEGIN { print "freq_hz,transmissibility,sd" } NR > 1 { print $1 "," $16 ",0.01" }' >"$tmp/seat.csv"
expect "weighted, mass series" 0 "$WCFIT" fit "$model" "$tmp/seat.csv" --observable seat --param cushion.k --format csv
close "$(value "$tmp/out" cushion.k)" 6e4 1e-6 && ok || bad "seat fit cushion.k: $(value "$tmp/out" cushion.k)"

# scripts/reproduce prints the paper's numbers beside wcfit's
expect "reproduce" 0 sh "$top_srcdir/scripts/reproduce" "$WCFIT"
grep -q '^torso peak  *2.92  *2.918 ' "$tmp/out" && ok || bad "reproduce torso row: $(grep '^torso peak ' "$tmp/out")"
grep -q '^goodness of fit epsilon (eq. 36)  *84 %  *n/a ' "$tmp/out" && ok || bad "reproduce epsilon row"

finish

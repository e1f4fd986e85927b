#!/bin/sh
# design.sh: whole-command tests of wcfit design: the report in table and
# CSV, constraints met and active, an infeasible design (exit 1, the
# closest point reported and the -o file kept), the trade-off curve, a
# zener cushion's parameters, and bad arguments (exit 2).
set -u
. "${top_srcdir:?}/tests/lib.sh"
model="$top_srcdir/params/foam.yaml"
kc="--param cushion.k=5e4:5e5:log --param cushion.c=100:5000:log"

# the seat peak with the lowest natural frequency kept at 1.5 Hz or more
# shellcheck disable=SC2086
expect "design csv" 0 "$WCFIT" design "$model" $kc --minimize seat_transmissibility_peak \
    --constraint "f1_hz>=1.5" --starts 2 --format csv -o "$tmp/d.csv"
[ "$(value "$tmp/d.csv" feasible)" = 1 ] && ok || bad "not feasible: $(cat "$tmp/d.csv")"
f1=$(value "$tmp/d.csv" constraint:f1_hz)
near "$f1" 1.5 1e-6 || awk -v f="$f1" 'BEGIN { exit !(f > 1.5) }' && ok || bad "f1 $f1 below 1.5"
# the reported point is what wcfit peaks and modes give there
k=$(value "$tmp/d.csv" cushion.k) c=$(value "$tmp/d.csv" cushion.c) obj=$(value "$tmp/d.csv" objective_value)
expect "peaks at the optimum" 0 "$WCFIT" peaks "$model" --set cushion.k="$k" --set cushion.c="$c" --format csv --select seat_transmissibility
close "$(awk -F, '$1 == "seat_transmissibility" { print $2 }' "$tmp/out")" "$obj" 1e-9 && ok || bad "objective $obj against peaks $(cat "$tmp/out")"
expect "modes at the optimum" 0 "$WCFIT" modes "$model" --set cushion.k="$k" --set cushion.c="$c" --format csv
close "$(awk -F, 'NR == 2 { print $2 }' "$tmp/out")" "$f1" 1e-9 && ok || bad "f1 $f1 against modes"
# the table says what is active
# shellcheck disable=SC2086
expect "design table" 0 "$WCFIT" design "$model" $kc --minimize seat_wrms_ms2 --road C --speed 1 \
    --constraint "cushion_deflection_mm<=8" --starts 1
grep -q '^cushion_deflection_mm  *8  *<= 8  active$' "$tmp/out" && grep -q '^verdict: optimum found; 1 of 1 constraints active$' "$tmp/out" &&
    ok || bad "table: $(cat "$tmp/out")"
# infeasible: exit 1, the closest point in the kept output
# shellcheck disable=SC2086
expect "infeasible" 1 "$WCFIT" design "$model" $kc --minimize seat_transmissibility_peak \
    --constraint "cushion_deflection_mm<=1" --starts 1 -o "$tmp/inf.txt"
grep -q "no parameters within the bounds meet the constraints" "$tmp/err" && grep -q 'VIOLATED' "$tmp/inf.txt" &&
    grep -q '^cushion.k .* 500000 .*(at a bound)$' "$tmp/inf.txt" && ok || bad "infeasible: $(cat "$tmp/err" "$tmp/inf.txt")"
# the trade-off: every row within its limit, the objective rising as the limit falls
# shellcheck disable=SC2086
expect "tradeoff" 0 "$WCFIT" design "$model" $kc --minimize seat_transmissibility_peak \
    --constraint "f1_hz>=1.45" --starts 1 --tradeoff cushion="$tmp/t.csv" --tradeoff-points 3 \
    --set cushion.k=6e4
[ "$(grep -v '^#' "$tmp/t.csv" | head -n 1)" = "limit_mm,cushion_deflection_mm,objective,cushion.k,cushion.c,feasible" ] &&
    ok || bad "tradeoff header: $(head -n 2 "$tmp/t.csv")"
awk -F, '/^#/ || /^limit/ { next } { n++; if ($2 > $1 * (1 + 1e-6) || $6 != 1 || (n > 1 && $3 < prev - 1e-9)) bad = 1; prev = $3 }
    END { exit !(n >= 1 && !bad) }' "$tmp/t.csv" && ok || bad "tradeoff rows: $(cat "$tmp/t.csv")"
# the reported point is judged where it is, also when the trade-off curve
# improved it (its constraints' active flags were the search's point's):
# f1 at its bound at the stiffest cushion
# shellcheck disable=SC2086
expect "tradeoff, judged" 0 "$WCFIT" design "$model" $kc --minimize seat_transmissibility_peak \
    --constraint "f1_hz<=1.5461107" --starts 1 --tradeoff cushion="$tmp/t4.csv" --tradeoff-points 3 \
    --set cushion.k=6e4 --format csv
[ "$(value "$tmp/out" constraint:f1_hz:active)" = 1 ] && close "$(value "$tmp/out" cushion.k)" 5e5 1e-6 &&
    ok || bad "tradeoff, judged: $(cat "$tmp/out")"
# a zener cushion's branch as design parameters
expect "zener design" 0 "$WCFIT" design "$top_srcdir/params/foam_zener.yaml" \
    --param cushion.k1=1e4:2e5:log --param cushion.c1=300:1e4:log --minimize seat_transmissibility_peak --starts 1 --format csv
[ "$(value "$tmp/out" feasible)" = 1 ] && ok || bad "zener: $(cat "$tmp/out")"

# bad arguments
expect "no objective" 2 "$WCFIT" design "$model" --param cushion.k=5e4:5e5
grep -q '^wcfit: design: give --minimize OBJECTIVE' "$tmp/err" && ok || bad "no objective: $(cat "$tmp/err")"
expect "no parameter" 2 "$WCFIT" design "$model" --minimize seat_transmissibility_peak
grep -q '^wcfit: design: give 1 to 16 --param PATH=LO:HI\[:log\]' "$tmp/err" && ok || bad "no param: $(cat "$tmp/err")"
expect "unknown quantity" 2 "$WCFIT" design "$model" --param cushion.k=5e4:5e5 --minimize seat_wobble
grep -q "^wcfit: --minimize: objective: unknown quantity 'seat_wobble'" "$tmp/err" && ok || bad "quantity: $(cat "$tmp/err")"
expect "ride without input" 2 "$WCFIT" design "$model" --param cushion.k=5e4:5e5 --minimize seat_percent
grep -q '^wcfit: design: give --road A..H (with --speed) or --psd FILE' "$tmp/err" && ok || bad "ride: $(cat "$tmp/err")"
expect "bad constraint" 2 "$WCFIT" design "$model" --param cushion.k=5e4:5e5 --minimize seat_transmissibility_peak --constraint "f1_hz=3"
grep -q "^wcfit: --constraint: constraint 'f1_hz=3': expected QUANTITY<=VALUE or QUANTITY>=VALUE" "$tmp/err" && ok || bad "constraint: $(cat "$tmp/err")"
expect "constraint of an unknown quantity" 2 "$WCFIT" design "$model" --param cushion.k=5e4:5e5 --minimize seat_transmissibility_peak --constraint "seat_comfort<=3"
grep -q "^wcfit: --constraint: constraint: unknown quantity 'seat_comfort'" "$tmp/err" && ok || bad "constraint quantity: $(cat "$tmp/err")"
expect "bad range" 2 "$WCFIT" design "$model" --param cushion.k=5e5:5e4 --minimize seat_transmissibility_peak
expect "zero branch" 2 "$WCFIT" design "$top_srcdir/params/foam_zener.yaml" --param cushion.c1=0:10 --minimize seat_transmissibility_peak
grep -q 'cushion.c1 must be > 0' "$tmp/err" && ok || bad "zero branch: $(cat "$tmp/err")"
expect "twice" 2 "$WCFIT" design "$model" --param cushion.k=5e4:5e5 --param cushion.k=6e4:7e4 --minimize seat_transmissibility_peak
grep -q 'cushion.k is a design parameter twice' "$tmp/err" && ok || bad "twice: $(cat "$tmp/err")"
expect "switch" 2 "$WCFIT" design "$model" --param occupant.scale_tissue=0:1 --minimize seat_transmissibility_peak
expect "not a design option" 2 "$WCFIT" design "$model" --param cushion.k=5e4:5e5 --minimize seat_transmissibility_peak --input step:0.01
expect "tradeoff spec" 2 "$WCFIT" design "$model" --param cushion.k=5e4:5e5 --minimize seat_transmissibility_peak --starts 1 --tradeoff cushion
grep -q "^wcfit: --tradeoff: expected LINK=FILE" "$tmp/err" && ok || bad "tradeoff spec: $(cat "$tmp/err")"
expect "tradeoff link" 2 "$WCFIT" design "$model" --param cushion.k=5e4:5e5 --minimize seat_transmissibility_peak --starts 1 --tradeoff nolink="$tmp/x.csv"
[ ! -e "$tmp/x.csv" ] && ok || bad "a failed trade-off left its file"
# the trade-off file is an output like -o: checked before the search
printf 'masses: [{name: a, m: 2}]\nlinks: [{name: s, between: [a, ground], k: 800, c: 16}]\n' >"$tmp/m.yaml"
cp "$tmp/m.yaml" "$tmp/m0.yaml"
expect "tradeoff over the model" 2 "$WCFIT" design "$tmp/m.yaml" --param s.k=500:900 --minimize a_peak --tradeoff s="$tmp/m.yaml"
grep -q "output would overwrite the input" "$tmp/err" && [ ! -s "$tmp/out" ] && cmp -s "$tmp/m0.yaml" "$tmp/m.yaml" && ok || bad "tradeoff over the model: $(cat "$tmp/err")"
expect "minimize twice" 2 "$WCFIT" design "$model" --param cushion.k=5e4:5e5 --minimize seat_transmissibility_peak --minimize f1_hz
# feasibility first whatever the objective's scale: a weight of 1e200 or
# 1e-300 finds the same point (at 1e200 infeasible points once won)
wkc="--param cushion.k=1e4:1e6:log --param cushion.c=100:5000:log --constraint cushion_deflection_mm>=5 --starts 2 --format csv"
for w in 1 1e200 1e-300; do
    # shellcheck disable=SC2086
    expect "design weight $w" 0 "$WCFIT" design "$model" $wkc --minimize "$w*seat_transmissibility_peak" -o "$tmp/w$w.csv"
done
for w in 1e200 1e-300; do
    [ "$(value "$tmp/w$w.csv" cushion.k)" = "$(value "$tmp/w1.csv" cushion.k)" ] &&
        [ "$(value "$tmp/w$w.csv" cushion.c)" = "$(value "$tmp/w1.csv" cushion.c)" ] &&
        [ "$(value "$tmp/w$w.csv" feasible)" = 1 ] &&
        close "$(awk -v w="$w" -F, '$1 == "objective_value" { printf "%.17g\n", $2 / w }' "$tmp/w$w.csv")" "$(value "$tmp/w1.csv" objective_value)" 1e-11 &&
        ok || bad "weight $w changes the design: $(grep -E '^cushion.[kc],|objective_value|feasible' "$tmp/w$w.csv" | tr '\n' ' ')"
done
# the SQP on the README's cushion: closed-form derivatives, the first 3
# starts agree so the rest are skipped, no higher than Nelder-Mead's 8
# starts; --starts N runs N; a weight scales nothing; an unknown method is
# named
cush="--param cushion.k=5e4:5e5:log --param cushion.c=100:5000:log --minimize seat_wrms_ms2 --road C --speed 1 --constraint cushion_deflection_mm<=8 --format csv"
# shellcheck disable=SC2086
expect "sqp design" 0 "$WCFIT" design "$model" $cush -o "$tmp/sqp.csv"
# shellcheck disable=SC2086
expect "simplex design" 0 "$WCFIT" design "$model" $cush --method simplex --starts 8 -o "$tmp/nm.csv"
[ "$(value "$tmp/sqp.csv" method)" = sqp ] && [ "$(value "$tmp/sqp.csv" derivatives)" = closed-form ] &&
    [ "$(value "$tmp/sqp.csv" starts_run)" = 3 ] && [ "$(value "$tmp/sqp.csv" optima)" = 1 ] &&
    [ "$(value "$tmp/sqp.csv" evaluations)" -le 60 ] && [ "$(value "$tmp/nm.csv" method)" = simplex ] &&
    [ "$(value "$tmp/nm.csv" starts_run)" = 8 ] &&
    awk -v a="$(value "$tmp/sqp.csv" objective_value)" -v b="$(value "$tmp/nm.csv" objective_value)" \
        'BEGIN { exit !(a <= b * (1 + 1e-12) && a >= b * (1 - 1e-9)) }' &&
    ok || bad "sqp against simplex: $(tr '\n' ' ' <"$tmp/sqp.csv") / $(tr '\n' ' ' <"$tmp/nm.csv")"
# shellcheck disable=SC2086
expect "sqp --starts 5" 0 "$WCFIT" design "$model" $cush --starts 5 -o "$tmp/s5.csv"
[ "$(value "$tmp/s5.csv" starts_run)" = 5 ] && ok || bad "--starts 5 ran $(value "$tmp/s5.csv" starts_run)"
for w in 1e200 1e-300; do
    # shellcheck disable=SC2086
    expect "sqp weight $w" 0 "$WCFIT" design "$model" $(echo "$cush" | sed "s/seat_wrms_ms2/$w*seat_wrms_ms2/") -o "$tmp/sw.csv"
    # k is the active constraint's (1e-9); c minimises a function flat to
    # second order there, so the objective fixes it to about sqrt(eps) (1e-7)
    close "$(value "$tmp/sw.csv" cushion.k)" "$(value "$tmp/sqp.csv" cushion.k)" 1e-9 &&
        close "$(value "$tmp/sw.csv" cushion.c)" "$(value "$tmp/sqp.csv" cushion.c)" 1e-7 &&
        close "$(awk -v w="$w" -F, '$1 == "objective_value" { printf "%.17g\n", $2 / w }' "$tmp/sw.csv")" "$(value "$tmp/sqp.csv" objective_value)" 1e-11 &&
        ok || bad "sqp weight $w: $(grep -E '^cushion.[kc],|^objective_value' "$tmp/sw.csv" | tr '\n' ' ')"
done
# every one of 8 starts reaches the optimum to 1e-9, with the deflection
# or SEAT bound active (a start that began where the box forbids the
# linearised constraint once stopped 3e-9 short)
for con in "cushion_deflection_mm<=8" "seat_percent>=95"; do
    # shellcheck disable=SC2086
    expect "sqp 8 starts, $con" 0 "$WCFIT" design "$model" $(echo "$cush" | sed "s/cushion_deflection_mm<=8/$con/") --starts 8 -o "$tmp/s8.csv"
    [ "$(value "$tmp/s8.csv" optima)" = 1 ] && [ "$(value "$tmp/s8.csv" constraint:${con%%[<>]*}:active)" = 1 ] &&
        ok || bad "sqp 8 starts, $con: $(tr '\n' ' ' <"$tmp/s8.csv")"
done
# shellcheck disable=SC2086
expect "unknown method" 2 "$WCFIT" design "$model" $cush --method newton
grep -q "^wcfit: --method: unknown method 'newton' (expected sqp or simplex)$" "$tmp/err" && ok || bad "method: $(cat "$tmp/err")"
# a peak objective of an undamped model: inf everywhere, and the reason said
printf 'masses: [{name: a, m: 1}]\nlinks: [{name: g, between: [a, ground], k: 100, c: 0}]\n' >"$tmp/u.yaml"
expect "undamped objective" 1 "$WCFIT" design "$tmp/u.yaml" --param g.k=10:1000 --minimize a_peak
grep -q '^wcfit: design: no evaluation succeeded (the objective is inf at g.k=100)' "$tmp/err" && ok || bad "undamped: $(cat "$tmp/err")"
finish

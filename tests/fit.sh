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
[ "$(cut -d, -f1 "$tmp/out" | tr '\n' ' ')" = "quantity model data observable kind method fit measured_numbers free_parameters cushion.k cushion.k.start cushion.k.lower cushion.k.upper cushion.k.at_bound cushion.k.identifiable cushion.c cushion.c.start cushion.c.lower cushion.c.upper cushion.c.at_bound cushion.c.identifiable measured_peak_freq_hz measured_peak peak_freq_hz_before peak_before peak_freq_hz peak reached iterations function_evaluations jacobian_evaluations converged stopped warning warning verdict " ] && ok || bad "fit csv rows: $(cut -d, -f1 "$tmp/out" | tr '\n' ' ')"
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

# confidence intervals of a curve fit: the curve the model makes with k =
# 6e4, c = 900, with 2 % noise from a fixed seed (awk's srand), sd column
"$WCFIT" frf "$model" --set cushion.k=6e4 --set cushion.c=900 --points 25 --log |
    awk -F, 'BEGIN { srand(4); print "freq_hz,transmissibility,sd" }
             NR > 1 { printf "%s,%.8f,0.02\n", $1, $24 + 0.02 * (rand() + rand() + rand() - 1.5) * 2 }' >"$tmp/noisy.csv"
for m in covariance profile bootstrap; do
    expect "fit --ci $m" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --ci $m --format csv
    cp "$tmp/out" "$tmp/ci_$m.csv"
    [ "$(value "$tmp/out" ci_method)" = $m ] && ok || bad "--ci $m: ci_method row"
    # nested intervals around the fitted value, at each level
    for p in cushion.k cushion.c; do
        v=$(value "$tmp/out" $p)
        awk -F, -v p=$p -v v="$v" '$1 ~ "^" p "\\.ci[123]_lower$" { lo[substr($1, length(p) + 4, 1)] = $2 }
                                   $1 ~ "^" p "\\.ci[123]_upper$" { hi[substr($1, length(p) + 4, 1)] = $2 }
            END { exit !(lo[3] < lo[2] && lo[2] < lo[1] && lo[1] < v && v < hi[1] && hi[1] < hi[2] && hi[2] < hi[3]) }' \
            "$tmp/out" && ok || bad "--ci $m: $p intervals not nested around $v"
    done
done
# profile and covariance intervals agree to a few per cent of their width
# on this nearly linear problem (the profile's are the exact ones)
for p in cushion.k cushion.c; do
    for l in 1 2; do
        a=$(value "$tmp/ci_profile.csv" $p.ci${l}_upper) b=$(value "$tmp/ci_covariance.csv" $p.ci${l}_upper)
        v=$(value "$tmp/ci_profile.csv" $p)
        awk -v a="$a" -v b="$b" -v v="$v" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 0.05 * (b - v)) }' &&
            ok || bad "$p level $l: profile $a, covariance $b"
    done
done
# the bootstrap: its seed decides, its thread count does not
expect "bootstrap seed 5, 1 thread" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --ci bootstrap --boot 200 --seed 5 --threads 1 --format json
cp "$tmp/out" "$tmp/b1.json"
expect "bootstrap seed 5, 3 threads" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --ci bootstrap --boot 200 --seed 5 --threads 3 --format json
cmp -s "$tmp/out" "$tmp/b1.json" && ok || bad "--threads changed the bootstrap"
grep -q '"replicates": 200, "seed": 5' "$tmp/out" && ok || bad "bootstrap JSON: replicates and seed"
expect "bootstrap seed 6" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --ci bootstrap --boot 200 --seed 6 --threads 3 --format json
cmp -s "$tmp/out" "$tmp/b1.json" && bad "--seed 6 gave seed 5's bootstrap" || ok
expect "profile table" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --ci profile
grep -q '^confidence intervals: profile (profile likelihood, F test), 1/2/3 sigma = 68.27/95.45/99.73 %' "$tmp/out" && ok || bad "profile table heading"
# where it cannot apply: exit 2, saying why
expect "--ci on peak data" 2 "$WCFIT" fit "$model" "$gm" --ci profile
grep -q '^wcfit: --ci profile: profile intervals need curve data' "$tmp/err" && ok || bad "--ci on a peak: $(cat "$tmp/err")"
expect "--boot without bootstrap" 2 "$WCFIT" fit "$model" "$tmp/noisy.csv" --ci profile --boot 100
grep -q '^wcfit: --boot needs --ci bootstrap' "$tmp/err" && ok || bad "--boot message: $(cat "$tmp/err")"
expect "too few replicates" 2 "$WCFIT" fit "$model" "$tmp/noisy.csv" --ci bootstrap --boot 5
grep -q '^wcfit: --ci bootstrap: a bootstrap needs at least 10 replicates, got 5' "$tmp/err" && ok || bad "--boot 5: $(cat "$tmp/err")"
expect "unknown --ci" 2 "$WCFIT" fit "$model" "$tmp/noisy.csv" --ci jackknife
grep -q "^wcfit: --ci: unknown method 'jackknife' (expected covariance, profile or bootstrap)" "$tmp/err" && ok || bad "--ci jackknife: $(cat "$tmp/err")"

# --band: the fitted curve with bands from the covariance, or from the bootstrap
expect "fit --band" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --band "$tmp/band.csv" --format csv
[ "$(grep -v '^#' "$tmp/band.csv" | head -n 1)" = "freq_hz,transmissibility,lower_1sigma,upper_1sigma,lower_2sigma,upper_2sigma,lower_3sigma,upper_3sigma,pred_lower_1sigma,pred_upper_1sigma,pred_lower_2sigma,pred_upper_2sigma,pred_lower_3sigma,pred_upper_3sigma" ] && ok || bad "band header"
# the prediction band: each side of the confidence band widened by t s,
# s = sd 0.02 sqrt(chi2_red), t Student's on 23 degrees of freedom (the
# quantiles from scipy.stats.t.ppf)
red=$(value "$tmp/out" chi2_red)
awk -F, -v red="$red" 'BEGIN { t[1] = 1.0222168; t[2] = 2.1147266; t[3] = 3.3613204 }
    !/^#/ && $1 + 0 > 0 { s = 0.02 * sqrt(red)
        for (l = 1; l <= 3; l++) {
            a = $2 - $(1 + 2 * l); b = $(2 + 2 * l) - $2
            pa = $2 - $(7 + 2 * l); pb = $(8 + 2 * l) - $2
            wa = sqrt(a * a + t[l] * t[l] * s * s); wb = sqrt(b * b + t[l] * t[l] * s * s)
            if ((pa - wa) ^ 2 > (1e-5 * wa) ^ 2 || (pb - wb) ^ 2 > (1e-5 * wb) ^ 2) bad++ } }
    END { exit bad > 0 }' "$tmp/band.csv" && grep -q '^# prediction bands' "$tmp/band.csv" && grep -q '^# confidence bands' "$tmp/band.csv" &&
    ok || bad "prediction band is not the confidence band widened by the noise"
[ "$(grep -vc '^#' "$tmp/band.csv")" -eq 201 ] && ok || bad "band rows"
awk -F, '!/^#/ && NR > 1 && $1 + 0 > 0 { if (!($7 < $5 && $5 < $3 && $3 < $2 && $2 < $4 && $4 < $6 && $6 < $8)) bad++ } END { exit bad > 0 }' "$tmp/band.csv" && ok || bad "band levels not nested"
# its centre is the fitted curve: the model's own FRF at the fitted values
k=$(value "$tmp/out" cushion.k) c=$(value "$tmp/out" cushion.c)
"$WCFIT" frf "$model" --set cushion.k=$k --set cushion.c=$c --points 200 --log | awk -F, 'NR > 1 { print $24 }' >"$tmp/frf_fitted"
grep -v '^#' "$tmp/band.csv" | awk -F, 'NR > 1 { print $2 }' | paste -d, - "$tmp/frf_fitted" |
    awk -F, '{ d = $1 - $2; if (d < 0) d = -d; if (d > 1e-9 * $2) bad++ } END { exit bad > 0 }' && ok || bad "band centre is not the fitted curve"
expect "fit --band from the bootstrap" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --ci bootstrap --boot 200 --band "$tmp/bband.csv"
grep -q "^# confidence bands (the fitted curve's): percentiles of 200 bootstrap replicates (seed 1)" "$tmp/bband.csv" && ok || bad "bootstrap band heading"
expect "--band on peak data" 2 "$WCFIT" fit "$model" "$gm" --band "$tmp/pband.csv"
grep -q '^wcfit: --band needs curve data' "$tmp/err" && ok || bad "--band on a peak: $(cat "$tmp/err")"
[ ! -e "$tmp/pband.csv" ] && ok || bad "a failed --band left its file"
# --chi2-map: chi2 over two parameters, the others re-fitted, for contours
expect "fit --chi2-map" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --ci profile --chi2-map cushion.k,cushion.c="$tmp/map.csv" --map-points 15 --format csv
[ "$(grep -v '^#' "$tmp/map.csv" | head -n 1)" = "cushion.k,cushion.c,chi2,probability,sigma" ] && ok || bad "map header"
[ "$(grep -vc '^#' "$tmp/map.csv")" -eq 226 ] && ok || bad "map rows"
best=$(value "$tmp/out" chi2)
# no point below the fit's chi2; the map's corners lie beyond the 3 sigma region
awk -F, -v b="$best" '!/^#/ && $3 + 0 > 0 { if ($3 < b * (1 - 1e-9)) low++ } END { exit low > 0 }' "$tmp/map.csv" && ok || bad "a map point below the fit's chi2 $best"
grep -v '^#' "$tmp/map.csv" | awk -F, 'NR == 2 || NR == 226 { if (!($5 > 3)) bad++ } END { exit bad > 0 }' && ok || bad "map corners inside 3 sigma"
# three fitted parameters and no --ci: the range from the covariance of all
expect "fit --chi2-map, 3 parameters" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --param cushion.k --param cushion.c --param pelvis_seat.k --chi2-map pelvis_seat.k,cushion.c="$tmp/map3.csv" --map-points 5
[ "$(grep -vc '^#' "$tmp/map3.csv")" -eq 26 ] && ok || bad "3-parameter map rows"
grep -q '^# pelvis_seat.k x cushion.c on 5 x 5 points; the other 1 parameters re-fitted' "$tmp/map3.csv" && ok || bad "3-parameter map heading"
expect "--map-points alone" 2 "$WCFIT" fit "$model" "$tmp/noisy.csv" --map-points 9
grep -q '^wcfit: --map-points needs --chi2-map' "$tmp/err" && ok || bad "--map-points: $(cat "$tmp/err")"
expect "--chi2-map of an unfitted path" 2 "$WCFIT" fit "$model" "$tmp/noisy.csv" --chi2-map cushion.k,head.m="$tmp/m2.csv"
grep -q "^wcfit: --chi2-map cushion.k,head.m=.*: 'head.m' is not a fitted parameter" "$tmp/err" && ok || bad "--chi2-map head.m: $(cat "$tmp/err")"
expect "--chi2-map on peak data" 2 "$WCFIT" fit "$model" "$gm" --chi2-map cushion.k,cushion.c="$tmp/m3.csv"
grep -q '^wcfit: --chi2-map needs curve data' "$tmp/err" && ok || bad "--chi2-map on a peak: $(cat "$tmp/err")"
[ ! -e "$tmp/m3.csv" ] && ok || bad "a failed --chi2-map left its file"

# joint fits: two occupants on one cushion, the second's body mass in its
# file's "# set:" line; one fit of k and c to both
"$WCFIT" frf "$model" --set cushion.k=6e4 --set cushion.c=900 --points 20 --log |
    awk -F, 'NR == 1 { print "freq_hz,transmissibility"; next } { print $1 "," $24 }' >"$tmp/j1.csv"
"$WCFIT" frf "$model" --set cushion.k=6e4 --set cushion.c=900 --set occupant.body_mass=60 --points 25 --log |
    awk -F, 'BEGIN { print "# set: occupant.body_mass=60" } NR == 1 { print "freq_hz,transmissibility"; next } { print $1 "," $24 }' >"$tmp/j2.csv"
expect "joint fit" 0 "$WCFIT" fit "$model" "$tmp/j1.csv" "$tmp/j2.csv" --format csv
close "$(value "$tmp/out" cushion.k)" 6e4 1e-6 && ok || bad "joint cushion.k: $(value "$tmp/out" cushion.k)"
close "$(value "$tmp/out" cushion.c)" 900 1e-6 && ok || bad "joint cushion.c: $(value "$tmp/out" cushion.c)"
[ "$(value "$tmp/out" measured_numbers)" = 45 ] && ok || bad "joint measured numbers"
[ "$(value "$tmp/out" set2.points)" = 25 ] && [ "$(value "$tmp/out" set2.context)" = "occupant.body_mass=60" ] && ok || bad "joint set rows"
awk -F, '$1 == "set1.r2" || $1 == "set2.r2" { if (!($2 > 0.999999)) bad++ } END { exit bad > 0 }' "$tmp/out" && ok || bad "joint per-set r2"
expect "joint fit json" 0 "$WCFIT" fit "$model" "$tmp/j1.csv" "$tmp/j2.csv" --format json
grep -q '"sets": \[' "$tmp/out" && grep -q '"context": "occupant.body_mass=60"' "$tmp/out" && ok || bad "joint JSON sets"
# the context is applied to a single data set too, and matters: without
# it the 60 kg curve is fitted by other values
expect "context applied" 0 "$WCFIT" fit "$model" "$tmp/j2.csv" --format csv
close "$(value "$tmp/out" cushion.k)" 6e4 1e-6 && ok || bad "context fit cushion.k: $(value "$tmp/out" cushion.k)"
grep -v '^# set:' "$tmp/j2.csv" >"$tmp/j2bare.csv"
expect "no context" 0 "$WCFIT" fit "$model" "$tmp/j2bare.csv" --format csv
close "$(value "$tmp/out" cushion.k)" 6e4 1e-3 && bad "the context made no difference" || ok
# refused: a context naming a fitted parameter, a misspelt path, a peak in
# a joint fit, and what a joint fit does not do yet
printf '# set: cushion.k=5e4\n1,1\n2,1.1\n3,0.9\n' >"$tmp/jc.csv"
expect "context of a fitted parameter" 2 "$WCFIT" fit "$model" "$tmp/jc.csv"
grep -q "jc.csv:1:8: # set: cushion.k is a fitted parameter" "$tmp/err" && ok || bad "fitted context: $(cat "$tmp/err")"
printf '# set: cushon.k=5e4\n1,1\n2,1.1\n3,0.9\n' >"$tmp/jd.csv"
expect "misspelt context" 2 "$WCFIT" fit "$model" "$tmp/jd.csv"
grep -q "jd.csv:1:8: # set: cushon.k=5e4: unknown path 'cushon.k'; did you mean cushion.k" "$tmp/err" && ok || bad "misspelt context: $(cat "$tmp/err")"
expect "joint with a peak" 2 "$WCFIT" fit "$model" "$tmp/j1.csv" "$gm"
grep -q 'a joint fit takes curve data, not a peak' "$tmp/err" && ok || bad "joint peak: $(cat "$tmp/err")"
expect "joint profile" 2 "$WCFIT" fit "$model" "$tmp/j1.csv" "$tmp/j2.csv" --ci profile
grep -q 'not available yet (a joint fit gives --ci covariance)' "$tmp/err" && ok || bad "joint profile: $(cat "$tmp/err")"

# killed midway with three outputs open: none is left, nor any temporary file
"$WCFIT" fit "$model" "$tmp/noisy.csv" --ci bootstrap --boot 1000000 --threads 1 -o "$tmp/k.txt" --write-model "$tmp/k.yaml" --band "$tmp/k.csv" &
pid=$!
sleep 1
kill -TERM "$pid"
wait "$pid"
[ $? -ne 0 ] && ok || bad "the killed fit exited 0"
[ -z "$(ls "$tmp" | grep '^k\.')" ] && ok || bad "a killed fit left: $(ls "$tmp" | grep '^k\.')"

# scripts/reproduce prints the paper's numbers beside wcfit's
expect "reproduce" 0 sh "$top_srcdir/scripts/reproduce" "$WCFIT"
grep -q '^torso peak  *2.92  *2.918 ' "$tmp/out" && ok || bad "reproduce torso row: $(grep '^torso peak ' "$tmp/out")"
grep -q '^goodness of fit epsilon (eq. 36)  *84 %  *n/a ' "$tmp/out" && ok || bad "reproduce epsilon row"

# a start on a bound does not decide the result (the sine transform is
# flat there): c from its lower bound 10, k from its lower bound 1000, and
# a springpot's order from its bound 1, each to the values that made the
# curve (before: c 15.37, alpha 0.5709)
for st in cushion.c=10 cushion.k=1000 cushion.c=1e5; do
    expect "start on a bound $st" 0 "$WCFIT" fit "$model" "$tmp/curve.csv" --set $st --format csv
    close "$(value "$tmp/out" cushion.k)" 6e4 1e-6 && close "$(value "$tmp/out" cushion.c)" 900 1e-6 &&
        ok || bad "start $st: k $(value "$tmp/out" cushion.k), c $(value "$tmp/out" cushion.c)"
done
frac="$top_srcdir/params/foam_fractional.yaml"
"$WCFIT" frf "$frac" --set cushion.c=3000 --set cushion.alpha=0.6 --select seat_transmissibility --df 0.25 --format csv |
    awk -F, 'BEGIN { print "# observable: seat_transmissibility" } NR > 1 { print $1 "," $2 }' >"$tmp/frac.csv"
expect "alpha from its bound" 0 "$WCFIT" fit "$frac" "$tmp/frac.csv" --param cushion.k --param cushion.c --param cushion.alpha --set cushion.alpha=1 --format csv
close "$(value "$tmp/out" cushion.alpha)" 0.6 1e-6 && close "$(value "$tmp/out" cushion.c)" 3000 1e-6 &&
    ok || bad "alpha from 1: $(value "$tmp/out" cushion.alpha), c $(value "$tmp/out" cushion.c)"
# covariance intervals where the parameters are fitted, ln p: positive,
# symmetric in ln p, and held and marked at a bound (c fitted to its bound
# 10 from noisy data of c = 40 once reached -221 N s/m)
for p in cushion.k cushion.c; do
    v=$(value "$tmp/ci_covariance.csv" $p)
    for l in 1 2 3; do
        lo=$(value "$tmp/ci_covariance.csv" $p.ci${l}_lower) hi=$(value "$tmp/ci_covariance.csv" $p.ci${l}_upper)
        awk -v lo="$lo" -v hi="$hi" -v v="$v" 'BEGIN { d = log(hi / v) - log(v / lo); if (d < 0) d = -d; exit !(lo > 0 && d < 1e-6 * log(hi / v)) }' &&
            ok || bad "$p level $l: covariance interval $lo .. $hi not symmetric in ln p about $v"
    done
done
"$WCFIT" frf "$model" --set cushion.k=6e4 --set cushion.c=40 --points 25 --log |
    awk -F, 'BEGIN { srand(4); print "freq_hz,transmissibility,sd" }
             NR > 1 { printf "%s,%.8f,0.05\n", $1, $24 + 0.05 * (rand() + rand() + rand() - 1.5) * 2 }' >"$tmp/low_c.csv"
for m in covariance bootstrap; do
    expect "low c, $m" 0 "$WCFIT" fit "$model" "$tmp/low_c.csv" --ci $m --format csv
    [ "$(value "$tmp/out" cushion.c)" = 10 ] && [ "$(value "$tmp/out" cushion.c.ci3_lower)" = 10 ] &&
        [ "$(value "$tmp/out" cushion.c.ci3_lower_at_limit)" = 1 ] && ok ||
        bad "low c, $m: c $(value "$tmp/out" cushion.c), 3 sigma lower $(value "$tmp/out" cushion.c.ci3_lower) marked $(value "$tmp/out" cushion.c.ci3_lower_at_limit)"
done
# a band from a parameter the data cannot tell from another (two springs
# in parallel) is refused, not written with zero width; a parameter the
# curve does not depend on at all (a tyre for the seat/frame ratio) is
# refused before the fit (it once ran to inf: "wcfit: " and exit 1)
printf 'masses: [{name: a, m: 10}]\nlinks:\n  - {name: g1, between: [a, ground], k: 5000, c: 50}\n  - {name: g2, between: [a, ground], k: 3000, c: 0}\n' >"$tmp/par.yaml"
"$WCFIT" frf "$tmp/par.yaml" --points 30 --log --format csv |
    awk -F, 'BEGIN { print "# observable: a"; print "freq_hz,transmissibility" } NR > 1 { print $1 "," $2 }' >"$tmp/par.csv"
expect "band, parallel springs" 2 "$WCFIT" fit "$tmp/par.yaml" "$tmp/par.csv" --param g1.k --param g2.k --band "$tmp/pb.csv"
grep -q '^wcfit: --band: a band from the covariance needs every fitted parameter determined: g[12].k is not' "$tmp/err" && [ ! -e "$tmp/pb.csv" ] &&
    ok || bad "parallel band: $(cat "$tmp/err")"
expect "invisible parameter" 2 "$WCFIT" fit "$model" "$tmp/noisy.csv" --param cushion.k --param cushion.c --param front_tire_ground.k
grep -q '^wcfit: front_tire_ground.k does not change the fitted curve at any data frequency' "$tmp/err" && ok || bad "invisible: $(cat "$tmp/err")"
# --absolute-sigma: standard errors from the sd as given, not scaled by
# chi2_red (lmfit's scale_covar=False): the scaled ones over sqrt(chi2_red)
expect "absolute sigma" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --absolute-sigma --format csv
cp "$tmp/out" "$tmp/abs.csv"
red=$(value "$tmp/ci_covariance.csv" chi2_red)
for p in cushion.k cushion.c; do
    a=$(awk -F, -v p=$p '$1 == p { print $3 }' "$tmp/abs.csv") s=$(awk -F, -v p=$p '$1 == p { print $3 }' "$tmp/ci_covariance.csv")
    close "$a" "$(awk -v s="$s" -v r="$red" 'BEGIN { printf "%.17g", s / sqrt(r) }')" 1e-9 && ok || bad "$p: absolute stderr $a, scaled $s, chi2_red $red"
done
grep -q 'standard errors from the sd as given (absolute sigma)' "$tmp/err" || "$WCFIT" fit "$model" "$tmp/noisy.csv" --absolute-sigma | grep -q '^method: .*standard errors from the sd as given (absolute sigma)' && ok || bad "absolute sigma not said"
# its profile: chi2 reaches chi2_best + 1 at the 1 sigma ends (checked by
# re-fitting c with k held there)
expect "absolute sigma profile" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --absolute-sigma --ci profile --format csv
best=$(value "$tmp/out" chi2) klo=$(value "$tmp/out" cushion.k.ci1_lower)
expect "held at the profile end" 0 "$WCFIT" fit "$model" "$tmp/noisy.csv" --set cushion.k="$klo" --param cushion.c --format csv
close "$(value "$tmp/out" chi2)" "$(awk -v b="$best" 'BEGIN { printf "%.17g", b + 1 }')" 1e-6 && ok || bad "absolute profile: chi2 $(value "$tmp/out" chi2) at k = $klo, best $best"
expect "absolute sigma without sd" 2 "$WCFIT" fit "$model" "$tmp/curve.csv" --absolute-sigma
grep -q "^wcfit: $tmp/curve.csv: absolute sigma takes the data's sd as the measurement's: the data have no sd column" "$tmp/err" && ok || bad "absolute without sd: $(cat "$tmp/err")"
# joint fits: sd for every set or none; one measurement twice (a symbolic
# link, a copy) is refused, not counted twice
expect "joint, mixed sd" 2 "$WCFIT" fit "$model" "$tmp/noisy.csv" "$tmp/curve.csv"
grep -q "^wcfit: $tmp/noisy.csv has an sd column and $tmp/curve.csv has none" "$tmp/err" && ok || bad "mixed sd: $(cat "$tmp/err")"
ln -s "$tmp/noisy.csv" "$tmp/link.csv"
cp "$tmp/noisy.csv" "$tmp/copy.csv"
for twin in link copy; do
    expect "joint, same data ($twin)" 2 "$WCFIT" fit "$model" "$tmp/noisy.csv" "$tmp/$twin.csv"
    grep -q "^wcfit: $tmp/$twin.csv holds the same points of the same observable as $tmp/noisy.csv" "$tmp/err" && ok || bad "same data ($twin): $(cat "$tmp/err")"
done
# a bootstrap on 3 points (1 degree of freedom) says it is unreliable
(head -n 1 "$tmp/noisy.csv"; sed -n '8p;14p;20p' "$tmp/noisy.csv") >"$tmp/three.csv"
expect "bootstrap, 3 points" 0 "$WCFIT" fit "$model" "$tmp/three.csv" --ci bootstrap --boot 100
grep -q '^warning: the bootstrap rests on 1 degree of freedom (3 points, 2 parameters)' "$tmp/out" && ok || bad "3-point bootstrap: $(grep warning "$tmp/out")"
# --write-model writes what was fitted: the data's context (# set:) too,
# so the written model reproduces the fitted curve (it once wrote the
# base body mass: 0.57 off)
"$WCFIT" frf "$model" --set occupant.body_mass=60 --set cushion.k=6e4 --set cushion.c=900 --points 30 --log |
    awk -F, 'BEGIN { print "# set: occupant.body_mass=60" } NR > 1 { print $1 "," $24 }' >"$tmp/ctx.csv"
expect "write-model with a context" 0 "$WCFIT" fit "$model" "$tmp/ctx.csv" --write-model "$tmp/ctx.yaml"
grep -q '^# with the data.s context: occupant.body_mass=60' "$tmp/ctx.yaml" && ok || bad "context not recorded in the model"
"$WCFIT" frf "$tmp/ctx.yaml" --points 30 --log | awk -F, 'NR > 1 { print $24 }' >"$tmp/ctx_fitted"
grep -v '^#' "$tmp/ctx.csv" | paste -d, "$tmp/ctx_fitted" - |
    awk -F, '{ d = $1 - $3; if (d < 0) d = -d; if (d > 1e-8) bad++ } END { exit bad > 0 || NR != 30 }' && ok || bad "the written model does not reproduce the fitted curve"
# --columns: a spreadsheet's export, the header's names picked; the same
# fit as the plain file of those columns
"$WCFIT" frf "$model" --points 12 --log --fmin 1 --fmax 12 |
    awk -F, 'NR > 1 && $0 !~ /^#/ { printf "run7,%s,%.6f,%.6f,0.02\n", $1, $NF, $(NF - 1) }' >"$tmp/body.csv"
{ echo "Run,Frequency (Hz),Phase (deg),|T|,u(|T|)"; awk -F, '{ print $1 "," $2 ",0," $4 "," $5 }' "$tmp/body.csv"; } >"$tmp/wide.csv"
{ echo "freq_hz,transmissibility,sd"; awk -F, '{ print $2 "," $4 "," $5 }' "$tmp/body.csv"; } >"$tmp/narrow.csv"
"$WCFIT" fit "$model" "$tmp/wide.csv" --columns "Frequency (Hz),|T|,u(|T|)" --format csv 2>&1 | grep -v '^data,' >"$tmp/a"
"$WCFIT" fit "$model" "$tmp/narrow.csv" --format csv 2>&1 | grep -v '^data,' >"$tmp/b"
grep -q '^cushion.k,' "$tmp/a" && cmp -s "$tmp/a" "$tmp/b" && ok || bad "--columns: $(diff "$tmp/a" "$tmp/b" | head -4)"
expect "--columns, one name" 2 "$WCFIT" fit "$model" "$tmp/wide.csv" --columns "Frequency (Hz)"
grep -q "^wcfit: --columns: name the header's frequency and transmissibility columns" "$tmp/err" && ok || bad "--columns message: $(cat "$tmp/err")"
expect "--columns, a name not in the header" 2 "$WCFIT" fit "$model" "$tmp/wide.csv" --columns "f,|T|"
grep -q "wide.csv:1:1: the header has no column 'f' (the frequency column asked for)" "$tmp/err" && ok || bad "--columns, missing: $(cat "$tmp/err")"
# a fit that ends on its bound (exp(log(hi)) rounds past hi) starts its
# intervals, band and chi2 map there: none refuses it as "outside its bounds"
printf 'freq_hz,transmissibility\n' >"$tmp/flat.csv"
for f in 1 2 3 4 5 6 7 8 9 10 11 12; do echo "$f,1.0" >>"$tmp/flat.csv"; done
for hi in 2.3e6 7e6 4.1e6 1.9e6; do
    for o in "--ci bootstrap" "--ci profile" "--band $tmp/b.csv" "--chi2-map cushion.k,cushion.c=$tmp/m.csv --map-points 5"; do
        # shellcheck disable=SC2086
        expect "on its bound $hi, $o" 0 "$WCFIT" fit "$top_srcdir/params/foam.yaml" "$tmp/flat.csv" --bound cushion.k=1e3:$hi $o
    done
done
# --fit phase --absolute-sigma takes the phase's sd: data with
# phase_sd_deg and no sd are fitted, data without it refused
"$WCFIT" road --road C --speed 1 --duration 60 --dt 0.002 --acceleration -o "$tmp/road.csv" &&
    "$WCFIT" respond "$top_srcdir/params/foam.yaml" --input "$tmp/road.csv:acceleration_ms2" --periodic --select frame,seat -o "$tmp/ride.csv" &&
    "$WCFIT" estimate "$tmp/ride.csv" --input frame --response seat --segment 4 --fmax 20 -o "$tmp/e.csv" || bad "the estimate for the phase fit"
grep -v '^#' "$tmp/e.csv" | cut -d, -f1,2,4,5 | sed '1i # observable: seat_transmissibility' >"$tmp/phsd.csv"
expect "phase, absolute sigma, phase_sd only" 0 "$WCFIT" fit "$top_srcdir/params/foam.yaml" "$tmp/phsd.csv" --fit phase --absolute-sigma
grep -q 'standard errors from the sd as given (absolute sigma)' "$tmp/out" && ok || bad "phase absolute sigma: $(head -5 "$tmp/out")"
grep -v '^#' "$tmp/e.csv" | cut -d, -f1,2,4 >"$tmp/ph.csv"
expect "phase, absolute sigma, no phase_sd" 2 "$WCFIT" fit "$top_srcdir/params/foam.yaml" "$tmp/ph.csv" --fit phase --absolute-sigma
grep -q "absolute sigma takes the data's phase_sd_deg as the measurement's: the data have none" "$tmp/err" && ok || bad "no phase sd: $(cat "$tmp/err")"
# R's write.csv quotes the header (and may quote numbers); a spreadsheet
# may end every line with a separator: both read as the plain file
printf '"freq_hz","transmissibility"\n"1",1.0\n2,1.05\n3,1.1\n4,1.2\n5,1.1\n' >"$tmp/rq.csv"
printf 'freq_hz,transmissibility,\n1,1.0,\n2,1.05,\n3,1.1,\n4,1.2,\n5,1.1,\n' >"$tmp/tc.csv"
printf 'freq_hz,transmissibility\n1,1.0\n2,1.05\n3,1.1\n4,1.2\n5,1.1\n' >"$tmp/plain.csv"
for f in plain rq tc; do
    expect "data file $f" 0 "$WCFIT" fit "$top_srcdir/params/foam.yaml" "$tmp/$f.csv" --format csv
    grep -E '^cushion\.[kc],' "$tmp/out" >"$tmp/fit_$f"
done
cmp -s "$tmp/fit_plain" "$tmp/fit_rq" && cmp -s "$tmp/fit_plain" "$tmp/fit_tc" && [ -s "$tmp/fit_plain" ] && ok || bad "quoted or trailing-comma data fit otherwise"
finish

#!/bin/sh
# bad_input.sh: every malformed model in tests/bad/ and every bad command
# line ends with exit status 2 and a message "wcfit: FILE:LINE:COL: ..." (or
# "wcfit: ..." where no position exists), never a crash.
# Each tests/bad/*.yaml starts with "# expect: [LINE:COL: ]MESSAGE-START".
set -u
. "${top_srcdir:?}/tests/lib.sh"

# check NAME EXPECTED-STDERR-PREFIX COMMAND...: exit 2, stderr starts so
check() {
    name=$1 want=$2
    shift 2
    n=$((n + 1))
    "$@" >"$tmp/out" 2>"$tmp/err"
    rc=$?
    got=$(head -n 1 "$tmp/err")
    case "$got" in
    "$want"*) prefix_ok=1 ;;
    *) prefix_ok=0 ;;
    esac
    if [ "$rc" -ne 2 ] || [ "$prefix_ok" -ne 1 ]; then
        echo "FAIL: $name: exit $rc, stderr: $got"
        echo "      expected exit 2, stderr starting: $want"
        fail=$((fail + 1))
    fi
}

cd "$top_srcdir/tests/bad" || exit 1
for f in *.yaml; do
    expect=$(sed -n '1s/^# expect: //p' "$f")
    [ -n "$expect" ] || { echo "FAIL: $f has no '# expect:' line"; fail=$((fail + 1)); continue; }
    case "$expect" in
    [0-9]*:[0-9]*:*) want="wcfit: $f:$expect" ;;
    *) want="wcfit: $f: $expect" ;;
    esac
    for cmd in peaks modes frf; do
        check "$f ($cmd)" "$want" "$WCFIT" "$cmd" "$f"
    done
done

model="$top_srcdir/params/foam.yaml"

# bad data files for the fit; "# args:" adds arguments
cd "$top_srcdir/tests/bad/data" || exit 1
for f in *.csv; do
    expect=$(sed -n 's/^# expect: //p' "$f" | head -n 1)
    args=$(sed -n 's/^# args: //p' "$f" | head -n 1)
    case "$expect" in
    [0-9]*:[0-9]*:*) want="wcfit: $f:$expect" ;;
    *) want="wcfit: $f: $expect" ;;
    esac
    # shellcheck disable=SC2086
    check "$f" "$want" "$WCFIT" fit "$model" "$f" $args
done
: >"$tmp/empty.csv"
check "empty data file" "wcfit: $tmp/empty.csv: no data rows" "$WCFIT" "$model" "$tmp/empty.csv"
check "data is a directory" "wcfit: $top_srcdir/data: is a directory" "$WCFIT" fit "$model" "$top_srcdir/data"
check "missing data file" "wcfit: nothere.csv: cannot open" "$WCFIT" fit "$model" nothere.csv
check "fit without data" "wcfit: fit: expected MODEL and DATA files, got 1" "$WCFIT" fit "$model"
check "fit unknown --param" "wcfit: unknown path 'cushion.q'" "$WCFIT" fit "$model" "$top_srcdir/data/garcia_mendez.csv" --param cushion.q
check "fit unknown --observable" "wcfit: --observable: unknown observable 'x'" "$WCFIT" fit "$model" "$top_srcdir/data/garcia_mendez.csv" --observable x
check "fit bad --bound" "wcfit: cushion.k: the bounds 9..1 need 0 < lo < hi (parameters are fitted in log space)" "$WCFIT" fit "$model" "$top_srcdir/data/garcia_mendez.csv" --bound cushion.k=9:1
check "fit --bound of unfitted" "wcfit: --bound head.m=1:9: 'head.m' is not a fitted parameter" "$WCFIT" fit "$model" "$top_srcdir/data/garcia_mendez.csv" --bound head.m=1:9
check "fit unknown method" "wcfit: --method: unknown method 'simplex' (expected lm, lmaccel or dogleg)" "$WCFIT" fit "$model" "$top_srcdir/data/garcia_mendez.csv" --method simplex
check "fit --max-iter 0" "wcfit: --max-iter: '0' is not a positive integer" "$WCFIT" fit "$model" "$top_srcdir/data/garcia_mendez.csv" --max-iter 0
cd "$top_srcdir" || exit 1
check "missing file" "wcfit: nothere.yaml: cannot open: No such file or directory" "$WCFIT" peaks nothere.yaml
check "directory" "wcfit: $top_srcdir/params: is a directory" "$WCFIT" peaks "$top_srcdir/params"
check "no model" "wcfit: peaks: expected one MODEL file, got 0" "$WCFIT" peaks
check "two models" "wcfit: frf: expected one MODEL file, got 2" "$WCFIT" frf "$model" "$model"
check "unknown --set path" "wcfit: --set nothing.k=1: unknown path 'nothing.k'" "$WCFIT" peaks "$model" --set nothing.k=1
check "misspelt --set path" "wcfit: --set cushon.k=1: unknown path 'cushon.k'; did you mean cushion.k or cushion.c? (expected" "$WCFIT" peaks "$model" --set cushon.k=1
check "misspelt group field" "wcfit: --set occupant.bodymass=80: unknown path 'occupant.bodymass'; did you mean occupant.body_mass? (expected" "$WCFIT" peaks "$model" --set occupant.bodymass=80
check "non-numeric --set" "wcfit: --set cushion.k=soft: value 'soft' is not a finite number" "$WCFIT" peaks "$model" --set cushion.k=soft
check "negative --set" "wcfit: --set cushion.c=-3: cushion.c must be >= 0, got -3" "$WCFIT" frf "$model" --set cushion.c=-3
check "--set without =" "wcfit: --set cushion.k: expected PATH=VALUE" "$WCFIT" modes "$model" --set cushion.k
check "--set disconnects" "wcfit: --set front_tire_ground.k=0, rear_tire_ground.k=0: " "$WCFIT" peaks "$model" --set front_tire_ground.k=0 --set rear_tire_ground.k=0
check "unknown command" "wcfit: unknown command 'fly'" "$WCFIT" fly "$model"
check "shorthand, bad model" "wcfit: nothere.yaml: cannot open" "$WCFIT" nothere.yaml data.csv
check "unknown option" "wcfit: unknown option '--frobnicate'" "$WCFIT" frf "$model" --frobnicate
check "option of another command" "wcfit: unknown option '--damped'" "$WCFIT" frf "$model" --damped
check "missing value" "wcfit: option '--fmin' needs a value" "$WCFIT" frf "$model" --fmin
check "bad number" "wcfit: --fmax: 'ten' is not a finite number" "$WCFIT" frf "$model" --fmax ten
check "fmin 0" "wcfit: --fmin 0: fmin must be > 0 Hz, got 0" "$WCFIT" frf "$model" --fmin 0
check "reversed range" "wcfit: --fmin 5 --fmax 1: empty frequency range: fmax 1 Hz is below fmin 5 Hz" "$WCFIT" frf "$model" --fmin 5 --fmax 1
check "df 0" "wcfit: --df 0: frequency step df must be > 0 Hz, got 0" "$WCFIT" frf "$model" --df 0
check "df and points" "wcfit: --df and --points cannot both be given" "$WCFIT" frf "$model" --df 0.1 --points 10
check "log without points" "wcfit: --log needs --points" "$WCFIT" frf "$model" --log
check "points 0" "wcfit: --points: '0' is not a positive integer" "$WCFIT" frf "$model" --points 0
check "third octave and df" "wcfit: --third-octave cannot be combined" "$WCFIT" frf "$model" --third-octave --df 1
check "unknown method" "wcfit: --method: unknown method 'fem'" "$WCFIT" frf "$model" --method fem
# --method selects what the command's table entry says, and only there
check "method of modes" "wcfit: unknown option '--method'" "$WCFIT" modes "$model" --method modal
check "frf method in a sweep" "wcfit: --method: unknown method 'modal' (expected fast or direct)" "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e5:2 --method modal
check "sweep method in frf" "wcfit: --method: unknown method 'fast' (expected direct or modal)" "$WCFIT" frf "$model" --method fast
check "fit method in peaks" "wcfit: --method: unknown method 'lm' (expected direct or modal)" "$WCFIT" peaks "$model" --method lm
# --input's spellings (the engine takes the values)
for spec in halfsine:0.02 step step:x bump:1 halfsine:1:2:3 halfsine:0.02:0.1x; do
    check "transient --input $spec" "wcfit: --input: expected halfsine:HEIGHT_M:DURATION_S, step:HEIGHT_M or file:CSV, got '$spec'" "$WCFIT" transient "$model" --input "$spec" --duration 1
done
check "transient zero-length bump" "wcfit: --input halfsine:0.02:0: the half-sine's duration must be > 0 s, got 0" "$WCFIT" transient "$model" --input halfsine:0.02:0 --duration 1
check "transient huge step" "wcfit: --input step:5000: the height 5000 m is beyond 1000 m" "$WCFIT" transient "$model" --input step:5000 --duration 1
check "transient missing profile" "wcfit: $top_srcdir/nothere.csv: cannot open" "$WCFIT" transient "$model" --input "file:$top_srcdir/nothere.csv" --duration 1
# --vary's spellings, then the engine's quantities
check "vary reversed" "wcfit: --vary cushion.k=5:1:3: cushion.k: the range's end 1 is below its start 5" "$WCFIT" sweep "$model" --vary cushion.k=5:1:3
check "vary switch" "wcfit: occupant.scale_tissue is a switch (0 or 1): vary it from 0 to 1 on 2 points of a grid" "$WCFIT" sweep "$model" --vary occupant.scale_tissue=0:1:3
check "vary twice" "wcfit: cushion.k is varied twice" "$WCFIT" sweep "$model" --vary cushion.k=1:2:2 --vary cushion.k=1:2:2
# more observables than a sweep takes: an error, not the first 64
{ echo "masses: [{name: a, m: 1}]"; echo "links: [{name: g, between: [a, ground], k: 1000, c: 10}]"
  echo "observables:"; i=0; while [ $i -lt 65 ]; do echo "  o$i: {num: a}"; i=$((i + 1)); done; } >"$tmp/obs65.yaml"
check "sweep of 65 observables" "wcfit: the model has 65 observables, more than the 64 a sweep takes: choose one with --observable" "$WCFIT" sweep "$tmp/obs65.yaml" --vary g.k=1e3:2e3:2
check "fit twice" "wcfit: cushion.k is fitted twice" "$WCFIT" fit "$model" "$top_srcdir/data/garcia_mendez.csv" --param cushion.k --param cushion.k
check "fit start outside bounds" "wcfit: cushion.k starts at 183200, outside its bounds 1..10" "$WCFIT" fit "$model" "$top_srcdir/data/garcia_mendez.csv" --bound cushion.k=1:10
check "unknown format" "wcfit: --format: unknown format 'xml'" "$WCFIT" peaks "$model" --format xml
check "peaks range too small" "wcfit: peak search needs at least 3" "$WCFIT" peaks "$model" --fmin 2 --fmax 2.01 --df 0.01
check "huge grid" "wcfit: --df 1e-09: frequency grid of more than" "$WCFIT" frf "$model" --df 1e-9

# link models: paths a link's model has not, branch values of 0, a modal
# FRF of a model with internal states
zener="$top_srcdir/params/foam_zener.yaml"
check "zener: cushion.c" "wcfit: --set cushion.c=5: 'cushion.c': cushion is a zener link, whose paths are cushion.k, .k1 and .c1" \
    "$WCFIT" frf "$zener" --set cushion.c=5
check "kelvin: k1" "wcfit: --set pelvis_seat.k1=5: 'pelvis_seat.k1': pelvis_seat is a kelvin link" "$WCFIT" frf "$zener" --set pelvis_seat.k1=5
check "branch k1 = 0" "wcfit: --set cushion.k1=0: cushion.k1 must be > 0" "$WCFIT" frf "$zener" --set cushion.k1=0
check "sweep branch from 0" "wcfit: --vary cushion.c1=0:1e4:3: cushion.c1 must be > 0" "$WCFIT" sweep "$zener" --vary cushion.c1=0:1e4:3
check "fit zener by default" "wcfit: 'cushion.c': cushion is a zener link" "$WCFIT" fit "$zener" "$top_srcdir/data/garcia_mendez.csv"
frac="$top_srcdir/params/foam_fractional.yaml"
check "alpha of a kelvin link" "wcfit: --set pelvis_seat.alpha=0.5: 'pelvis_seat.alpha': pelvis_seat is a kelvin link" "$WCFIT" frf "$frac" --set pelvis_seat.alpha=0.5
check "alpha above 1" "wcfit: --set cushion.alpha=1.2: cushion.alpha must be within (0, 1], got 1.2" "$WCFIT" frf "$frac" --set cushion.alpha=1.2
check "sweep alpha from 0" "wcfit: --vary cushion.alpha=0:1:3: cushion.alpha must be within (0, 1], got 0" "$WCFIT" sweep "$frac" --vary cushion.alpha=0:1:3
check "fractional transient" "wcfit: transient: a fractional link (c (i w)^alpha) has a memory of its whole past" "$WCFIT" transient "$frac" --input step:0.01 --duration 1
check "fractional damped modes" "wcfit: damped modes: a fractional link (c (i w)^alpha) has no finite state" "$WCFIT" modes "$frac" --damped
check "fractional alpha bound" "wcfit: cushion.alpha: the bounds 0.1..2 are beyond its domain (0, 1]" "$WCFIT" fit "$frac" "$top_srcdir/data/garcia_mendez.csv" --param cushion.alpha --bound cushion.alpha=0.1:2
check "modal zener" "wcfit: --method modal: the modal method takes springs and dampers only" "$WCFIT" frf "$zener" --method modal

# counts so large that count x size overflows size_t: a clear "out of
# memory" (exit 1), no crash, no temporary file left beside the output
printf 'freq_hz,transmissibility\n1,1.1\n2,1.5\n3,1.2\n4,0.9\n5,0.7\n' >"$tmp/c5.csv"
huge() {
    name=$1
    shift
    (cd "$tmp" && "$@" >"$tmp/out" 2>"$tmp/err")
    rc=$?
    [ "$rc" -eq 1 ] && grep -q "out of memory" "$tmp/err" && ok ||
        bad "$name: exit $rc, want 1 with out of memory: $(head -c 300 "$tmp/err")"
    ls "$tmp"/*.tmp.* >/dev/null 2>&1 && bad "$name left $(ls "$tmp"/*.tmp.*)" || ok
}
huge "tradeoff points" "$WCFIT" design "$model" --minimize seat_transmissibility_peak \
    --param cushion.k=1e4:1e6 --tradeoff cushion=to.csv --tradeoff-points 3689348814741910324 -o d.out
huge "fit bootstrap" "$WCFIT" fit "$model" "$tmp/c5.csv" --ci bootstrap --boot 2305843009213693952 -o f.out
huge "fit bootstrap 2^63" "$WCFIT" fit "$model" "$tmp/c5.csv" --ci bootstrap --boot 9223372036854775807 -o f.out
huge "sensitivity bootstrap" "$WCFIT" sensitivity "$model" --vary cushion.k=1e4:1e6 \
    --vary cushion.c=1e2:1e4 --samples 64 --boot 4611686018427387904 -o s.out

# every option acts or is refused; messages say what was given
dmin="--minimize seat_transmissibility_peak --param cushion.k=1e4:1e6"
check "tradeoff twice" "wcfit: --tradeoff is given twice" "$WCFIT" design "$model" $dmin --tradeoff cushion=a.csv --tradeoff cushion=b.csv
check "tradeoff points alone" "wcfit: --tradeoff-points: without --tradeoff" "$WCFIT" design "$model" $dmin --tradeoff-points 5
check "tradeoff points 1" "wcfit: --tradeoff-points: '1' is not an integer of at least 2" "$WCFIT" design "$model" $dmin --tradeoff cushion=a.csv --tradeoff-points 1
check "design range count" "wcfit: --param cushion.k=1e4:1e6:5: a range takes no count" "$WCFIT" design "$model" --minimize seat_transmissibility_peak --param cushion.k=1e4:1e6:5
check "design range says --param" "wcfit: --param cushion.k=1e4: expected PATH=LO:HI[:log]" "$WCFIT" design "$model" --minimize seat_transmissibility_peak --param cushion.k=1e4
check "sensitivity range count" "wcfit: --vary cushion.k=1e4:1e6:5: a range takes no count" "$WCFIT" sensitivity "$model" --vary cushion.k=1e4:1e6:5 --vary cushion.c=1e2:1e3
check "sensitivity empty range" "wcfit: --vary cushion.k=5e4:5e4: LO = HI: nothing varies" "$WCFIT" sensitivity "$model" --vary cushion.k=5e4:5e4 --vary cushion.c=1e2:1e3
printf 'masses: [{name: a, m: 1}]\nlinks: [{name: g, between: [a, ground], model: fractional, k: 10, c: 1, alpha: 1.0000001}]\n' >"$tmp/alpha.yaml"
check "alpha shown as given" "wcfit: $tmp/alpha.yaml:2:80: alpha must be within (0, 1] (the order of a springpot between a spring, 0, and a dashpot, 1), got 1.0000001" "$WCFIT" peaks "$tmp/alpha.yaml"
check "set alpha shown as given" "wcfit: --set cushion.alpha=1.0000001: cushion.alpha must be within (0, 1], got 1.0000001" "$WCFIT" peaks "$frac" --set cushion.alpha=1.0000001
check "command suggestion" "wcfit: unknown command 'desing'; did you mean design?" "$WCFIT" desing
check "option suggestion" "wcfit: unknown option '--selct'; did you mean --select or --set?" "$WCFIT" peaks "$model" --selct seat
"$WCFIT" seat "$model" --road C --speed 1 >"$tmp/seat.csv" 2>"$tmp/err"
[ -z "$(cut -d, -f1 "$tmp/seat.csv" | sort | uniq -d)" ] && ok || bad "seat table repeats $(cut -d, -f1 "$tmp/seat.csv" | sort | uniq -d | tr '\n' ' ')"
"$WCFIT" frf --help 2>&1 | sed -n 1,3p | grep -q -- '--third-octave\] \[--method' && ok || bad "frf --help: $("$WCFIT" frf --help 2>&1 | sed -n 1,3p)"

# one domain check for every range: a stiffness from 0 must keep a path to ground
for c in "design $model --minimize seat_transmissibility_peak --param cushion.k=0:1e5" \
         "sensitivity $model --vary cushion.k=0:1e5 --vary cushion.c=10:100" \
         "sweep $model --vary cushion.k=0:1e5:3"; do
    check "range from k=0: ${c%% *}" "wcfit: cushion.k = 0 (the range's start): " "$WCFIT" $c
done

# seeds: distinct seeds give distinct streams, or are refused
for sd in 0 4294967296; do
    check "seed $sd" "wcfit: --seed: '$sd' is not an integer from 1 to 4294967295" "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6 --lhs 4 --seed $sd
done

# a springpot of order 1e-12 is a spring of about c: the undamped resonance
# is where k + c w^alpha cos(alpha pi/2) = w^2 m (5.682968176 Hz), in the
# warning and the table alike, not the relaxed model's 5.627 Hz
printf 'masses: [{name: a, m: 80}]\nlinks: [{name: g, between: [a, ground], model: fractional, k: 1e5, c: 2000, alpha: 1e-12}]\n' >"$tmp/fr.yaml"
"$WCFIT" peaks "$tmp/fr.yaml" --format csv >"$tmp/out" 2>"$tmp/err"
grep -q '^wcfit: warning: 1 undamped resonance in range (the first at 5.682968176 Hz)' "$tmp/err" &&
    close "$(awk -F, '$1 == "a" { print $3 }' "$tmp/out")" 5.682968175698104 1e-10 && ok ||
    bad "springpot resonance: $(cat "$tmp/err" "$tmp/out")"
# design: ride options without ride quantities are refused
check "design --observable without ride" "wcfit: --observable, --weighting, --wheelbase and --duration choose how ride quantities" "$WCFIT" design "$model" $dmin --observable nosuch

# a Maxwell branch stiffer than double precision resolves beside its c1
# (k1/c1 beyond 1e7 1/s) is refused wherever it appears: in a model, by
# --set, at a range's corner, and where a fit runs to it (exit 1); it
# once gave real poles for the stable pair -12.5 +- 33.07i (k1 = 1e16)
z='masses: [{name: a, m: 80}]\nlinks: [{name: g, between: [a, ground], model: zener, k: 1e5, k1: %s, c1: 2000}]\n'
# shellcheck disable=SC2059
printf "$z" 1e16 >"$tmp/stiff.yaml"
check "stiff branch" "wcfit: $tmp/stiff.yaml:2:9: link 'g': its branch's k1/c1 = 5e+12 1/s is beyond 1e+07 1/s" "$WCFIT" modes "$tmp/stiff.yaml" --damped
# shellcheck disable=SC2059
printf "$z" 2e10 >"$tmp/limit.yaml"
check "stiff branch by --set" "wcfit: --set g.k1=1e12: $tmp/limit.yaml:2:9: link 'g': its branch's k1/c1" "$WCFIT" peaks "$tmp/limit.yaml" --set g.k1=1e12
check "stiff branch at a range's corner" "wcfit: g.k1 = 1e+10 (the range's end), g.c1 = 100 (the range's start): " "$WCFIT" design "$tmp/limit.yaml" --param g.k1=1e8:1e10:log --param g.c1=100:2000:log --minimize a_peak
"$WCFIT" frf "$model" --set cushion.c=1500 --points 30 --log | awk -F, 'NR > 1 { print $1 "," $24 }' >"$tmp/dash.csv"
"$WCFIT" fit "$top_srcdir/params/foam_zener.yaml" "$tmp/dash.csv" --set cushion.k1=2e10 --set cushion.k=183200 --param cushion.c1 >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && grep -q "^wcfit: the fit ran to values beyond what wcfit computes reliably: .*link 'cushion': its branch's k1/c1" "$tmp/err" &&
    ok || bad "fit to a stiff branch: exit $rc, $(cat "$tmp/err")"
# at the limit the damped pair is right: Newton on the characteristic
# polynomial m c1 s^3 + m k1 s^2 + c1 (k + k1) s + k k1 from the reported root
"$WCFIT" modes "$tmp/limit.yaml" --damped --format csv >"$tmp/out"
awk -F, '$1 == 1 { a = $6; b = $7 } END {
    m = 80; k = 1e5; k1 = 2e10; c1 = 2000; x = a; y = b
    for (i = 0; i < 40; i++) {
        x2 = x * x - y * y; y2 = 2 * x * y; x3 = x2 * x - y2 * y; y3 = x2 * y + y2 * x
        pr = m * c1 * x3 + m * k1 * x2 + c1 * (k + k1) * x + k * k1; pi = m * c1 * y3 + m * k1 * y2 + c1 * (k + k1) * y
        dr = 3 * m * c1 * x2 + 2 * m * k1 * x + c1 * (k + k1); di = 3 * m * c1 * y2 + 2 * m * k1 * y
        d = dr * dr + di * di; x -= (pr * dr + pi * di) / d; y -= (pi * dr - pr * di) / d
    }
    e = sqrt((a - x) ^ 2 + (b - y) ^ 2) / sqrt(x * x + y * y); exit !(b > 33 && e < 1e-10) }' "$tmp/out" &&
    ok || bad "damped pair at k1/c1 = 1e7: $(sed -n 2p "$tmp/out")"

# a huge number in an option is printed as a number, not 300 digits
printf 'time_s,frame,seat\n' >"$tmp/r.csv"
i=0; while [ $i -lt 40 ]; do echo "$i,$((i % 3)),$((i % 5))" >>"$tmp/r.csv"; i=$((i + 1)); done
check "--segment 1e300" "wcfit: --segment: a segment of 1e+300 s is 1e+300 samples at 1 Hz" "$WCFIT" estimate "$tmp/r.csv" --input frame --response seat --segment 1e300
check "--duration 1e300" "wcfit: road: --duration / --dt gives 4e+303 samples (16 to 1e8)" "$WCFIT" road --road C --speed 1 --duration 1e300
for f in "$tmp/err"; do [ "$(wc -c <"$f")" -lt 200 ] && ok || bad "a long message: $(wc -c <"$f") bytes"; done
finish

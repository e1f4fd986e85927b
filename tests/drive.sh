#!/bin/sh
# drive.sh: --drive MASS (the mass's motion prescribed) in every command of
# a model's responses.  params/foam.yaml with --drive seat is the occupant on
# a rigid seat: tests/models/occupant_rigid_seat.yaml (the same masses and
# links with pelvis_seat ending at the ground), an independent model file,
# so every number of frf, peaks, modes, sweep, fit, compare and transient
# must be the reference's (the same text); the apparent mass and impedance
# (frf --apparent-mass) against closed forms; and bad drives are refused.
set -u
. "${top_srcdir:?}/tests/lib.sh"
foam="$top_srcdir/params/foam.yaml"
ref="$top_srcdir/tests/models/occupant_rigid_seat.yaml"
same() { # what, command...: the command on foam --drive seat and on the reference
    what=$1 cmd=$2
    shift 2
    "$WCFIT" "$cmd" "$foam" --drive seat "$@" 2>"$tmp/err" | grep -v '^#' >"$tmp/a"
    "$WCFIT" "$cmd" "$ref" "$@" 2>>"$tmp/err" | grep -v '^#' >"$tmp/b"
    if [ -s "$tmp/a" ] && [ ! -s "$tmp/err" ] && cmp -s "$tmp/a" "$tmp/b"; then ok
    else bad "$what: $(head -2 "$tmp/err") $(diff "$tmp/a" "$tmp/b" | head -4)"; fi
}
same "frf" frf --fmin 0.5 --fmax 20 --df 0.25
same "frf, modal" frf --method modal --points 40 --log
same "peaks" peaks --format csv
same "modes" modes --format csv
same "damped modes" modes --damped --format csv
same "sweep of the seat's link" sweep --vary pelvis_seat.k=1e4:1e5:5:log --vary pelvis_seat.c=100:1000:3 --observable head --threads 1
same "sweep of a body mass" sweep --vary occupant.body_mass=50:110:4 --observable head --threads 2
same "transient" transient --input halfsine:0.02:0.1 --dt 0.01 --duration 2
# a fit of the driven model: the head's curve of the reference (noise-free)
"$WCFIT" frf "$ref" --set pelvis_seat.k=3e4 --set pelvis_seat.c=500 --points 30 --log |
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "head_mag") c = i
                       print "# observable: head\nfreq_hz,transmissibility"; next }
             { printf "%s,%s\n", $1, $c }' >"$tmp/head.csv"
expect "fit, driven" 0 "$WCFIT" fit "$foam" "$tmp/head.csv" --drive seat --param pelvis_seat.k --param pelvis_seat.c --format csv
grep -v '^model,' "$tmp/out" >"$tmp/fa"
expect "fit, reference" 0 "$WCFIT" fit "$ref" "$tmp/head.csv" --param pelvis_seat.k --param pelvis_seat.c --format csv
grep -v '^model,' "$tmp/out" >"$tmp/fb"
cmp -s "$tmp/fa" "$tmp/fb" && ok || bad "fit: $(diff "$tmp/fa" "$tmp/fb" | head -4)"
close "$(value "$tmp/fa" pelvis_seat.k)" 3e4 1e-6 && close "$(value "$tmp/fa" pelvis_seat.c)" 500 1e-6 &&
    ok || bad "the fit does not recover k 3e4, c 500: $(grep pelvis_seat "$tmp/fa")"
# compare: --drive applies to every model; two driven foams, one with a
# stiffer seat link, against each other
expect "compare" 0 "$WCFIT" compare "$foam" "$foam" --drive seat --set 2:pelvis_seat.k=4e4 --observable head --format csv
grep -q '^foam#2,' "$tmp/out" && ! grep -q '^foam#2,2.89964590228,' "$tmp/out" && ok || bad "compare --drive: $(head -3 "$tmp/out")"
expect "compare, a model without the mass" 2 "$WCFIT" compare "$foam" "$ref" --drive seat --observable head
grep -q "no mass of that name in $ref" "$tmp/err" && ok || bad "compare --drive on a model without the mass: $(cat "$tmp/err")"
# the apparent mass and impedance of one mass on a kelvin link, m z / (z -
# m w^2) and i w times it, against their closed forms (1e-10)
printf 'masses: [{name: a, m: 3}]\nlinks: [{name: g, between: [a, ground], k: 1000, c: 5}]\n' >"$tmp/one.yaml"
expect "apparent mass" 0 "$WCFIT" frf "$tmp/one.yaml" --apparent-mass --points 25 --log
awk -F, 'NR == 1 { next }
    { w = 2 * 3.141592653589793 * $1; zr = 1000; zi = 5 * w; dr = zr - 3 * w * w; d2 = dr * dr + zi * zi
      mr = 3 * (zr * dr + zi * zi) / d2; mi = 3 * (zi * dr - zr * zi) / d2
      m = sqrt(mr * mr + mi * mi); ph = atan2(mi, mr) * 180 / 3.141592653589793
      if ((($4 - m) ^ 2) ^ 0.5 > 1e-10 * m || (($5 - ph) ^ 2) ^ 0.5 > 1e-8 ||
          (($6 - w * m) ^ 2) ^ 0.5 > 1e-10 * w * m) bad++; n++ }
    END { exit !(n == 25 && !bad) }' "$tmp/out" && ok || bad "apparent mass of one mass: $(head -3 "$tmp/out")"
# a driven model's at low frequency: the occupant's mass (81.33 kg)
"$WCFIT" frf "$foam" --drive seat --apparent-mass --fmin 0.001 --fmax 0.002 --points 2 |
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "apparent_mass_kg") c = i; next }
             NR == 2 { d = $c - 81.33; exit !(d < 1e-4 && d > -1e-4) }' && ok ||
    bad "the apparent mass of the driven occupant at 1 mHz is not its 81.33 kg"
expect "apparent mass is frf's" 2 "$WCFIT" peaks "$foam" --apparent-mass
# a synthetic occupant (pelvis_seat k 3e4, c 500, body mass 70 kg) on the
# shaker: its seat-to-head transmissibility and apparent mass with 1 %
# noise (awk's srand: fixed); fitted alone and jointly, each recovers the
# three parameters within 3 of its standard errors and 2 %
"$WCFIT" frf "$foam" --drive seat --set pelvis_seat.k=3e4 --set pelvis_seat.c=500 \
    --set occupant.body_mass=70 --apparent-mass --points 40 --log >"$tmp/truth.csv"
awk -F, -v seed=3 'BEGIN { srand(seed) }
    NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "head_mag") h = i; if ($i == "apparent_mass_kg") a = i }
              print "# observable: head\nfreq_hz,transmissibility,sd" >"'"$tmp"'/stht.csv"
              print "# observable: apparent_mass\nfreq_hz,transmissibility,sd" >"'"$tmp"'/am.csv"; next }
    { e1 = 0.01 * $h * (rand() + rand() + rand() - 1.5) * 2; e2 = 0.01 * $a * (rand() + rand() + rand() - 1.5) * 2
      printf "%s,%.10g,%.10g\n", $1, $h + e1, 0.01 * $h >"'"$tmp"'/stht.csv"
      printf "%s,%.10g,%.10g\n", $1, $a + e2, 0.01 * $a >"'"$tmp"'/am.csv" }' "$tmp/truth.csv"
recovers() { # what, fit output
    for pv in pelvis_seat.k=3e4 pelvis_seat.c=500 occupant.body_mass=70; do
        path=${pv%%=*} want=${pv#*=}
        got=$(awk -F, -v p="$path" '$1 == p { print $2 }' "$2")
        se=$(awk -F, -v p="$path" '$1 == p { print $3 }' "$2")
        awk -v g="$got" -v w="$want" -v s="$se" 'BEGIN { d = g - w; if (d < 0) d = -d
            exit !(g != "" && d <= 3 * s + 1e-12 && d <= 0.02 * w) }' && ok ||
            bad "$1: $path $got +/- $se, not $want"
    done
}
for data in "$tmp/am.csv" "$tmp/stht.csv $tmp/am.csv"; do
    # shellcheck disable=SC2086
    expect "fit of $data" 0 "$WCFIT" fit "$foam" $data --drive seat --param pelvis_seat.k \
        --param pelvis_seat.c --param occupant.body_mass --format csv
    recovers "fit of $(basename "$data")" "$tmp/out"
done
grep -q '^set2.observable,apparent_mass' "$tmp/out" && grep -q '^set1.epsilon,' "$tmp/out" && ok ||
    bad "the joint fit's sets: $(grep '^set' "$tmp/out" | head -4)"
printf '# kind: peak\n# observable: apparent_mass\nfreq_hz,transmissibility\n2.5,80\n' >"$tmp/ampeak.csv"
expect "a peak of the apparent mass" 2 "$WCFIT" fit "$foam" "$tmp/ampeak.csv" --drive seat
grep -q 'a peak of the apparent mass is not fitted' "$tmp/err" && ok || bad "apparent mass peak: $(cat "$tmp/err")"
expect "a sweep of the apparent mass" 2 "$WCFIT" sweep "$foam" --drive seat --vary pelvis_seat.k=1e4:1e5:3 --observable apparent_mass
# declared in the model: "drive: seat" in a file that includes the paper's
printf 'include: [%s]\ndrive: seat\n' "$foam" >"$tmp/driven.yaml"
"$WCFIT" peaks "$tmp/driven.yaml" --format csv >"$tmp/a" 2>"$tmp/err" &&
    "$WCFIT" peaks "$ref" --format csv >"$tmp/b" && cmp -s "$tmp/a" "$tmp/b" && ok ||
    bad "drive: seat in the model file: $(cat "$tmp/err") $(diff "$tmp/a" "$tmp/b" | head -3)"
printf 'include: [%s]\ndrive: sat\n' "$foam" >"$tmp/bad1.yaml"
expect "drive: an unknown mass" 2 "$WCFIT" peaks "$tmp/bad1.yaml"
grep -q "^wcfit: $tmp/bad1.yaml:2:8: drive: no mass 'sat' in the model" "$tmp/err" && ok || bad "drive: sat: $(cat "$tmp/err")"
printf 'include: [%s]\n' "$tmp/driven.yaml" >"$tmp/bad2.yaml"
expect "drive: in an include" 2 "$WCFIT" peaks "$tmp/bad2.yaml"
grep -q "driven.yaml:2:8: drive: only the model file itself" "$tmp/err" && ok || bad "drive in an include: $(cat "$tmp/err")"
printf 'include: [%s]\ndrive: [seat]\n' "$foam" >"$tmp/bad3.yaml"
expect "drive: not a name" 2 "$WCFIT" peaks "$tmp/bad3.yaml"
grep -q "bad3.yaml:2:8: " "$tmp/err" && ok || bad "drive: [seat]: $(cat "$tmp/err")"
# bad drives
expect "no such mass" 2 "$WCFIT" frf "$foam" --drive nosuch
grep -q "^wcfit: --drive nosuch: no mass of that name in $foam" "$tmp/err" && ok || bad "no such mass: $(cat "$tmp/err")"
expect "ground" 2 "$WCFIT" peaks "$foam" --drive ground
expect "twice" 2 "$WCFIT" peaks "$foam" --drive seat --drive frame
grep -q 'given twice' "$tmp/err" && ok || bad "twice: $(cat "$tmp/err")"
expect "respond has --at" 2 "$WCFIT" respond "$foam" --drive seat
expect "a removed link's path" 2 "$WCFIT" sweep "$foam" --drive seat --vary cushion.k=1e4:1e5:3
# the set applies before the drive: a value set on a mass that goes is no error
expect "set, then drive" 0 "$WCFIT" peaks "$foam" --set frame.m=20 --drive seat
finish

#!/bin/sh
# ratio.sh: peaks of ratio observables (num/den: their peaks are at the
# zeros of den's response, where no mode and often no grid maximum points)
# on 24 random lightly damped models of 5-20 masses (tests/ratio_peaks.py,
# fixed seed), against an independent search in scipy (the Rosenbrock
# pencil's zeros, golden sections there, a 20000-point grid): every ratio
# series to 1e-7 of the reference at --df 0.05 and 0.001 by `peaks`, and by
# `sweep` (the search of sweeps and fits: undamped zeros damped to first
# order); the unbounded ones (an undamped leaf on den) as inf with the
# warning, and a sweep that meets one exits 1 naming it.  Skipped (77)
# without python3-scipy, unless WCFIT_REQUIRE_SCIPY=1 (CI installs it).
set -u
. "${top_srcdir:?}/tests/lib.sh"
py=/usr/bin/python3
need python3-scipy "${WCFIT_REQUIRE_SCIPY:-0}" "$py" -c 'import scipy'
"$py" "$top_srcdir/tests/ratio_peaks.py" make 7 "$tmp" 24 2>"$tmp/err" || bad "ratio_peaks.py: $(cat "$tmp/err")"
ninf=0 nfin=0
for y in "$tmp"/m*.yaml; do
    r=${y%.yaml}.ref
    for df in 0.05 0.001; do
        "$WCFIT" peaks "$y" --df "$df" --format csv >"$tmp/pk.csv" 2>"$tmp/pk.err" ||
            { bad "peaks $(basename "$y") --df $df: $(cat "$tmp/pk.err")"; continue; }
        while read -r name want f; do
            got=$(awk -F, -v q="$name" '$1 == q { print $2 }' "$tmp/pk.csv")
            if [ "$want" = inf ]; then
                [ "$got" = inf ] && grep -q 'unbounded\|undamped' "$tmp/pk.err" && ok ||
                    bad "peaks $(basename "$y") $name --df $df: $got, want inf at $f Hz with a warning"
                ninf=$((ninf + 1))
            else
                close "$got" "$want" 1e-7 && ok ||
                    bad "peaks $(basename "$y") $name --df $df: $got, want $want at $f Hz"
                nfin=$((nfin + 1))
            fi
        done <"$r"
    done
    # the sweep's search: a 2-point sweep of l0.k at the model's value
    k=$(awk '/name: l0,/ { for (i = 1; i <= NF; i++) if ($i == "k:") { v = $(i + 1); sub(",", "", v); print v } }' "$y")
    k2=$(awk -v k="$k" 'BEGIN { printf "%.17g", k * (1 + 1e-13) }')
    if grep -q ' inf ' "$r"; then
        expect "sweep $(basename "$y") unbounded" 1 "$WCFIT" sweep "$y" --vary "l0.k=$k:$k2:2" --df 0.05 --quiet
        grep -q 'unbounded' "$tmp/err" && ok || bad "sweep $(basename "$y"): $(cat "$tmp/err")"
        continue
    fi
    "$WCFIT" sweep "$y" --vary "l0.k=$k:$k2:2" --df 0.05 --quiet >"$tmp/sw.csv" 2>"$tmp/sw.err" ||
        { bad "sweep $(basename "$y"): $(cat "$tmp/sw.err")"; continue; }
    while read -r name want f; do
        got=$(grep -v '^#' "$tmp/sw.csv" | awk -F, -v q="${name}_peak" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == q) c = i } NR == 2 { print $c }')
        close "$got" "$want" 1e-7 && ok || bad "sweep $(basename "$y") $name: $got, want $want at $f Hz"
    done <"$r"
done
# the set must hold both kinds, or it tests less than it says
[ "$ninf" -ge 4 ] && [ "$nfin" -ge 100 ] && ok || bad "only $ninf unbounded and $nfin finite ratio peaks"
echo "ratio.sh: $nfin finite and $ninf unbounded ratio peaks checked"
finish

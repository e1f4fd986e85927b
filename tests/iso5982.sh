#!/bin/sh
# iso5982.sh: ISO 5982:2001's mean seat-to-head transmissibility
# (data/iso5982/stht_mean.csv) and the paper's occupant on a shaker
# (params/occupant/patil_rigid_seat.yaml) fitted to it.
# - every row of the data file is the transfer function of its header's
#   coefficients (numpy's complex arithmetic, not the generator's), and
#   scripts/iso5982 writes the file again byte for byte;
# - the shaker model is params/foam.yaml with its seat driven (the same
#   seat-to-head peaks);
# - the fit of pelvis_seat's k and c (k7, c7 of Table 1): what it finds,
#   and that it is a minimum of the sum of squares that frf's curve gives;
# - a model that reaches the ground only through its driven mass loads
#   with drive: and is refused without.
# The numpy part is skipped without python3-numpy unless WCFIT_REQUIRE_SCIPY=1.
set -u
. "${top_srcdir:?}/tests/lib.sh"
data="$top_srcdir/data/iso5982/stht_mean.csv"
shaker="$top_srcdir/params/occupant/patil_rigid_seat.yaml"
foam="$top_srcdir/params/foam.yaml"
py=/usr/bin/python3

# the file is what its header says
if "$py" -c 'import numpy' 2>/dev/null; then
    "$py" - "$data" >"$tmp/py" 2>&1 <<'PY'
import re, sys
import numpy as np
text = open(sys.argv[1]).read()
def coef(name):
    m = re.search(r'\b' + name + r' = ([0-9. ]+)', text)
    return [float(x) for x in m.group(1).split()]
K = coef('K')[0]; A = coef('A'); B = coef('B'); C = coef('C'); D = coef('D')
assert len(A) == len(B) == 3 and len(C) == len(D) == 4, (A, B, C, D)
def H(f):
    s = 1j * np.asarray(f, dtype=float)
    P = np.prod([s * s + a * s + b for a, b in zip(A, B)], axis=0)
    Q = np.prod([s * s + c * s + d for c, d in zip(C, D)], axis=0)
    return K * P / Q
rows = np.loadtxt(sys.argv[1], delimiter=',', comments='#', skiprows=15)
f, mag, ph = rows[:, 0], rows[:, 1], rows[:, 2]
h = H(f)
bad = 0
if not np.allclose(f, np.arange(1, 41) / 2, rtol=0, atol=0): print('frequencies'); bad = 1
e = np.max(np.abs(np.abs(h) - mag) / np.abs(h))
if e > 1e-9: print('modulus off by %g' % e); bad = 1
d = np.max(np.abs((np.degrees(np.angle(h)) - ph + 180) % 360 - 180))
if d > 1e-7: print('phase off by %g deg' % d); bad = 1
if abs(abs(H(0.0)) - 1.0002) > 5e-5: print('H(0) = %g, not 1.0002' % abs(H(0.0))); bad = 1
ff = np.linspace(0.5, 20, 39001)
i = np.argmax(np.abs(H(ff)))
print('peak %.4f at %.3f Hz' % (abs(H(ff[i])), ff[i]))
sys.exit(bad)
PY
    if [ $? -eq 0 ]; then ok; else bad "the data file against its coefficients: $(cat "$tmp/py")"; fi
    grep -q '^peak 1.5018 at 4.481 Hz$' "$tmp/py" && ok || bad "ISO 5982's mean peak: $(cat "$tmp/py")"
elif [ "${WCFIT_REQUIRE_SCIPY:-0}" = 1 ]; then
    bad "python3-numpy not found"
else
    echo "SKIP: python3-numpy not found: the data file is not checked against its coefficients"
fi
sh "$top_srcdir/scripts/iso5982" "$tmp/again.csv" && cmp -s "$tmp/again.csv" "$data" && ok ||
    bad "scripts/iso5982 does not write the shipped file again"

# the shaker model is the paper's model with its seat driven
"$WCFIT" peaks "$shaker" --select stht --fmax 20 --format csv 2>"$tmp/err" | sed 's/^stht,/head,/' >"$tmp/a"
"$WCFIT" peaks "$foam" --drive seat --select head --fmax 20 --format csv 2>>"$tmp/err" >"$tmp/b"
[ -s "$tmp/a" ] && [ ! -s "$tmp/err" ] && cmp -s "$tmp/a" "$tmp/b" && ok ||
    bad "the shaker model against foam.yaml --drive seat: $(cat "$tmp/err") $(diff "$tmp/a" "$tmp/b")"
grep -q '^head,2.89964590228,2.50345' "$tmp/a" && ok || bad "the paper's occupant's seat-to-head peak: $(cat "$tmp/a")"

# the fit of the tissue under the pelvis (k7, c7) to the standard's mean
expect "fit to ISO 5982" 0 "$WCFIT" fit "$shaker" "$data" --param pelvis_seat.k --param pelvis_seat.c --format csv
cp "$tmp/out" "$tmp/fit"
k=$(value "$tmp/fit" pelvis_seat.k) c=$(value "$tmp/fit" pelvis_seat.c)
close "$k" 378597.1 1e-5 && close "$c" 1704.058 1e-5 && ok || bad "fitted k7, c7: $k $c"
close "$(value "$tmp/fit" epsilon_before)" 0.1565692 1e-5 && close "$(value "$tmp/fit" epsilon)" 0.9092391 1e-5 &&
    ok || bad "epsilon: $(grep epsilon "$tmp/fit")"
# ... and says it cannot reach the standard's shape: its residuals run in
# 4 runs of signs where 21 are expected (the peak 1.24 against 1.50)
grep -q '^verdict,"not a fit: the model cannot describe these data (the residuals change sign in 4 runs where 21.0 are expected' "$tmp/fit" &&
    [ "$(value "$tmp/fit" lack_of_fit)" = 1 ] && ok || bad "verdict: $(grep verdict "$tmp/fit")"
# the phase too: a file of freq_hz,transmissibility,phase_deg (no sd columns)
expect "fit of the phase" 0 "$WCFIT" fit "$shaker" "$data" --param pelvis_seat.k --param pelvis_seat.c --fit phase --format csv
grep -q '^fit,phase' "$tmp/out" && close "$(value "$tmp/out" pelvis_seat.k)" 410749 1e-4 && ok ||
    bad "fit of the phase: $(grep -E '^(fit|pelvis_seat.k),' "$tmp/out")"
# a minimum of sum (|T| - T_iso)^2 over the data's frequencies, from frf
chi2() { # k c
    "$WCFIT" frf "$shaker" --set pelvis_seat.k="$1" --set pelvis_seat.c="$2" --fmin 0.5 --fmax 20 --df 0.5 |
        awk -F, 'NR == FNR { if ($0 !~ /^#/ && $1 + 0 > 0) t[$1 + 0] = $2; next }
                 FNR == 1 { for (j = 1; j <= NF; j++) if ($j == "stht_mag") col = j; next }
                 { d = $col - t[$1 + 0]; s += d * d; n++ }
                 END { if (n != 40) print "rows " n; else printf "%.12g\n", s }' "$data" -
}
best=$(chi2 "$k" "$c")
close "$best" "$(value "$tmp/fit" chi2_fitted)" 1e-6 && ok || bad "chi2 from frf $best, fit $(value "$tmp/fit" chi2_fitted)"
for kc in "$(awk -v k="$k" 'BEGIN { print k * 1.01 }') $c" "$(awk -v k="$k" 'BEGIN { print k / 1.01 }') $c" \
          "$k $(awk -v c="$c" 'BEGIN { print c * 1.01 }')" "$k $(awk -v c="$c" 'BEGIN { print c / 1.01 }')"; do
    # shellcheck disable=SC2086
    other=$(chi2 $kc)
    awk -v a="$other" -v b="$best" 'BEGIN { exit !(a > b) }' && ok || bad "not a minimum: chi2($kc) = $other <= $best"
done
# what the fitted occupant's peak is: lower than the standard's 1.50 at 4.48 Hz
"$WCFIT" peaks "$shaker" --set pelvis_seat.k="$k" --set pelvis_seat.c="$c" --select stht --fmax 20 --format csv >"$tmp/pk"
grep -q '^stht,1.2435.*,4.32' "$tmp/pk" && ok || bad "the fitted occupant's peak: $(cat "$tmp/pk")"

# a shaker's model floats without its drive
printf 'include: [%s]\nmasses:\n  - {name: seat, m: 1}\n' "$top_srcdir/params/occupant/patil.yaml" >"$tmp/float.yaml"
expect "no drive, no ground" 2 "$WCFIT" peaks "$tmp/float.yaml"
grep -q "patil.yaml:13:5: mass 'head' has no path of links with k > 0 to ground" "$tmp/err" && ok || bad "no drive: $(cat "$tmp/err")"
printf 'drive: seat\n' >>"$tmp/float.yaml"
expect "drive: seat, the ground through it" 0 "$WCFIT" peaks "$tmp/float.yaml"
printf '  - {name: loose, m: 2}\nlinks:\n  - {name: l, between: [loose, seat], k: 0, c: 10}\n' >"$tmp/loose.yaml"
cat "$tmp/float.yaml" "$tmp/loose.yaml" | sed '/^drive:/d' >"$tmp/f2.yaml"
printf 'drive: seat\n' >>"$tmp/f2.yaml"
expect "driven, a mass still floating" 2 "$WCFIT" peaks "$tmp/f2.yaml"
grep -q "f2.yaml:4:5: mass 'loose' has no path of links with k > 0 to ground" "$tmp/err" && ok || bad "loose: $(cat "$tmp/err")"
finish

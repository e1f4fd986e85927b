#!/bin/sh
# estimate.sh: wcfit estimate against scipy.signal (python3-scipy): two
# runs of a frame and two responses (tests/estimate_ref.py, seed 11; one
# run with a time_s column, one with '# sample_rate_hz:' and its columns in
# another order), for each window, detrend and estimator and two overlaps:
# the bins, |H|, phase, coherence, the random errors (Bendat & Piersol with
# Welch's equivalent averages) and the input's PSD against csd, welch and
# coherence pooled over the runs, to 1e-8 (prime segments, 1009 and 2003
# samples, by Bluestein's algorithm, too); then the data file through
# wcfit fit and the PSD through wcfit seat, and bad recordings (exit 2).
# Skipped (77) without python3-scipy, unless WCFIT_REQUIRE_SCIPY=1.
set -u
. "${top_srcdir:?}/tests/lib.sh"
py=/usr/bin/python3
need python3-scipy "${WCFIT_REQUIRE_SCIPY:-0}" "$py" -c 'import scipy'
ref="$top_srcdir/tests/estimate_ref.py"
"$py" "$ref" make "$tmp" 2>"$tmp/err" || bad "estimate_ref.py make: $(cat "$tmp/err")"
runs="$tmp/run1.csv $tmp/run2.csv"
for combo in "1009 500 hann mean h1" "2003 1001 hamming linear h2" "1000 500 hann mean h1" "1000 250 hamming linear h2" "512 0 boxcar none hv" \
    "1250 625 flattop mean h1" "1000 900 hann linear hv"; do
    set -- $combo
    seg=$(awk -v n="$1" 'BEGIN { printf "%.10g", n / 250 }') ov=$(awk -v a="$2" -v n="$1" 'BEGIN { printf "%.10g", a / n }')
    # shellcheck disable=SC2086
    expect "estimate $combo" 0 "$WCFIT" estimate $runs --input frame --response seat,back --segment "$seg" \
        --overlap "$ov" --window "$3" --detrend "$4" --estimator "$5" --fmax 40 -o "$tmp/est_{}.csv" --psd "$tmp/psd.csv"
    "$py" "$ref" check "$tmp" "$tmp/est_seat.csv" "$tmp/psd.csv" "$1" "$2" "$3" "$4" "$5" >"$tmp/cmp" 2>&1
    [ ! -s "$tmp/cmp" ] && ok || bad "estimate $combo: $(head -n 5 "$tmp/cmp")"
done
[ -s "$tmp/est_back.csv" ] && grep -q '^# observable: back_transmissibility' "$tmp/est_back.csv" && ok || bad "the second response's file"
grep -q "^# source: wcfit estimate of $tmp/run1.csv (sha256:[0-9a-f]\{64\}), $tmp/run2.csv (sha256:" "$tmp/est_seat.csv" && ok || bad "source line: $(grep source "$tmp/est_seat.csv")"
# the data file is fit's, the PSD seat's, as they are
# (these signals are not the model's: the fit reads the file, whether or
# not it converges; tests/roundtrip.sh fits a model's own estimate)
"$WCFIT" fit "$top_srcdir/params/foam.yaml" "$tmp/est_seat.csv" --format csv --max-iter 20 >"$tmp/out" 2>"$tmp/err"
st=$?
[ "$st" -ne 2 ] && grep -q '^kind,curve' "$tmp/out" && grep -q '^measured_numbers,' "$tmp/out" && ok || bad "fit reads the estimate: exit $st, $(head -n 3 "$tmp/err")"
expect "seat reads the PSD where it was measured" 0 "$WCFIT" seat "$top_srcdir/params/foam.yaml" --drive frame --psd "$tmp/psd.csv" --fmin 0.5 --fmax 40
grep -q '^# channel: frame$' "$tmp/psd.csv" && grep -q '^# units: (m/s^2)^2/Hz$' "$tmp/psd.csv" && ok || bad "the PSD says where and in what: $(head -n 5 "$tmp/psd.csv")"
expect "a frame PSD at the ground" 2 "$WCFIT" seat "$top_srcdir/params/foam.yaml" --psd "$tmp/psd.csv" --fmin 0.5 --fmax 40
grep -q "the PSD was measured on channel frame, not at the ground below the tyres: drive the mass it stands for .* (--drive MASS)" "$tmp/err" && ok || bad "frame PSD at the ground: $(cat "$tmp/err")"
# --min-coherence drops and counts
expect "min coherence" 0 "$WCFIT" estimate $runs --input frame --response back --segment 4 --min-coherence 0.9 -o "$tmp/mc.csv"
grep -q '^# dropped: [0-9]* of [0-9]* bins' "$tmp/mc.csv" && awk -F, '!/^#/ && NR > 1 && $1 + 0 > 0 && $6 <= 0.9 { b++ } END { exit b > 0 }' "$tmp/mc.csv" &&
    ok || bad "min coherence: $(grep -c . "$tmp/mc.csv") lines"

# bad recordings (tests/bad/recordings) and options: exit 2, positioned
b="$top_srcdir/tests/bad/recordings"
for c in "nan.csv:10:6: 'nan': a recording's samples must be finite" \
    "jitter.csv:13:1: time 0.1004 s is" \
    "short.csv: 2 samples: a recording needs at least 16" \
    "norate.csv:2:1: no time column (time_s, time, t, 'Time (s)', ...) and no '# sample_rate_hz: R' line: the sample rate is unknown; give the rate (--rate HZ)" \
    "twice.csv:2:7: column 'frame' is named twice" \
    "ragged.csv:4:2: 1 fields where the header has 2"; do
    f=${c%%:*}
    expect "bad recording: $f" 2 "$WCFIT" estimate "$b/$f" --input frame --response seat --segment 0.1
    grep -qF "wcfit: $b/$c" "$tmp/err" && ok || bad "$f: $(cat "$tmp/err")"
done
r="$tmp/bad.csv"
printf 'time_s,frame,seat\n' >"$r"
i=0; while [ $i -lt 40 ]; do printf '%s,%s,%s\n' "$(awk -v i=$i 'BEGIN { print i / 100 }')" $((i % 3)) $((i % 4)) >>"$r"; i=$((i + 1)); done
printf '# sample_rate_hz: 200\nframe,seat\n' >"$tmp/rate200.csv"
i=0; while [ $i -lt 40 ]; do printf '%s,%s\n' $i $((i % 5)) >>"$tmp/rate200.csv"; i=$((i + 1)); done
expect "rates differ" 2 "$WCFIT" estimate "$r" "$tmp/rate200.csv" --input frame --response seat --segment 0.1
grep -q "is sampled at 200 Hz and $r at 100 Hz" "$tmp/err" && ok || bad "rates: $(cat "$tmp/err")"
expect "no such channel" 2 "$WCFIT" estimate "$r" --input frame --response sat --segment 0.1
grep -q "^wcfit: --response sat: $r has no such channel (it has: frame, seat)" "$tmp/err" && ok || bad "channel: $(cat "$tmp/err")"
expect "same run twice" 2 "$WCFIT" estimate "$r" "$r" --input frame --response seat --segment 0.1
expect "segment too long" 2 "$WCFIT" estimate "$r" --input frame --response seat --segment 10
grep -q "^wcfit: --segment: a segment of 10 s is 1000 samples" "$tmp/err" && ok || bad "segment: $(cat "$tmp/err")"
expect "unknown window" 2 "$WCFIT" estimate "$r" --input frame --response seat --window hanning
grep -q "^wcfit: --window: unknown window 'hanning' (expected hann, hamming, boxcar or flattop)" "$tmp/err" && ok || bad "window: $(cat "$tmp/err")"
expect "several responses, one file" 2 "$WCFIT" estimate $runs --input frame --response seat,back -o "$tmp/one.csv"
# a clipped channel is said
"$py" -c "
import sys
lines = open('$tmp/run1.csv').read().splitlines()
out = []
hi = max(float(l.split(',')[2]) for l in lines[2:])
for i, l in enumerate(lines):
    if 1000 <= i < 1012:
        f = l.split(','); f[2] = repr(hi); l = ','.join(f)
    out.append(l)
open('$tmp/clip.csv', 'w').write('\n'.join(out) + '\n')
"
expect "clipping" 0 "$WCFIT" estimate "$tmp/clip.csv" --input frame --response seat --segment 4 -o "$tmp/clip_est.csv"
grep -q "^wcfit: warning: $tmp/clip.csv: channel seat has 1[23] samples in runs of 8 or more at its extreme value: clipped?" "$tmp/err" && ok || bad "clipping: $(cat "$tmp/err")"
# the same run as a 32-bit PCM WAV (python's wave module): its channels
# named by --channels, its samples times --full-scale; the estimate equals
# the CSV's to the WAV's rounding (2^-31 of full scale)
fs=$("$py" - "$tmp/run1.csv" "$tmp/run1.wav" <<'PYEOF'
import struct, sys, wave
rows = [l.strip().split(",") for l in open(sys.argv[1]) if not l.startswith("#")]
data = [[float(v) for v in r] for r in rows[1:]]
big = 1.01 * max(abs(v) for r in data for v in r[1:])
rate = round(1 / (data[1][0] - data[0][0]))
frames = b"".join(struct.pack("<3i", *[round(v / big * 2147483647) for v in r[1:]]) for r in data)
with wave.open(sys.argv[2], "wb") as w:
    w.setnchannels(3); w.setsampwidth(4); w.setframerate(rate); w.writeframes(frames)
print("%.17g" % (big * 2147483648 / 2147483647))  # libsndfile reads k / 2^31
PYEOF
)
expect "estimate csv" 0 "$WCFIT" estimate "$tmp/run1.csv" --input frame --response seat --segment 4 -o "$tmp/e_csv.csv"
expect "estimate wav" 0 "$WCFIT" estimate "$tmp/run1.wav" --channels frame,seat,back --full-scale "$fs" --input frame --response seat --segment 4 -o "$tmp/e_wav.csv"
paste -d, "$tmp/e_csv.csv" "$tmp/e_wav.csv" | awk -F, '/^#/ || /^freq/ { next } { d = $2 - $8; if (d < 0) d = -d; if (d > 1e-7 * $2) b++; n++ } END { exit !(n > 10 && !b) }' && ok || bad "the WAV's estimate is not the CSV's"
expect "wav without names" 2 "$WCFIT" estimate "$tmp/run1.wav" --input frame --response seat
grep -q "frame" "$tmp/err" && ok || bad "unnamed WAV: $(cat "$tmp/err")"
expect "names for a csv" 2 "$WCFIT" estimate "$tmp/run1.csv" --channels a,b,c --input frame --response seat
grep -q "^wcfit: $tmp/run1.csv: not a sound file" "$tmp/err" && ok || bad "csv with names: $(cat "$tmp/err")"
# the PSD and the estimate may not be one file; --fmin beyond Nyquist
expect "psd over the estimate" 2 "$WCFIT" estimate $runs --input frame --response seat -o "$tmp/same.csv" --psd "$tmp/same.csv"
grep -q "already an output" "$tmp/err" && [ ! -e "$tmp/same.csv" ] && ok || bad "psd over the estimate: $(cat "$tmp/err")"
expect "fmin beyond Nyquist" 2 "$WCFIT" estimate $runs --input frame --response seat --fmin 200
grep -q "^wcfit: --fmin 200 Hz is above the recordings' Nyquist frequency 125 Hz" "$tmp/err" && ok || bad "fmin: $(cat "$tmp/err")"
finish

#!/bin/sh
# daq.sh: a recording as a DAQ writes it (a byte-order mark, a preamble, a
# quoted 'Time (s)' header with units, values in g with the +1 g of a
# DC-coupled accelerometer) gives, through estimate -> fit -> evaluate ->
# seat, the numbers of the same recording written clean in m/s^2; and the
# recordings that have no right answer (a dead channel, one segment, a
# FIFO, a MATLAB file, unknown units) are refused, each with its reason.
set -u
. "${top_srcdir:?}/tests/lib.sh"
py=$(command -v python3 || command -v python) || { echo "SKIP: python3 not found"; exit 77; }
foam="$top_srcdir/params/foam.yaml"

# the clean recording: the paper's model on a class C road at 1.5 m/s,
# 120 s at 500 Hz (wcfit road, wcfit respond), with sensor noise on the seat
expect "road" 0 "$WCFIT" road --road C --speed 1.5 --duration 120 --dt 0.002 --acceleration -o "$tmp/road.csv"
expect "respond" 0 "$WCFIT" respond "$foam" --input "$tmp/road.csv:acceleration_ms2" -o "$tmp/resp.csv"
"$py" - "$tmp" <<'EOF' || bad "writing the recordings"
import random, sys
tmp = sys.argv[1]
rows = [l.split(",") for l in open(tmp + "/resp.csv") if not l.startswith("#")]
head, rows = rows[0], rows[1:]
fi, si = head.index("frame"), head.index("seat")
random.seed(7)
g = 9.80665
with open(tmp + "/clean.csv", "w") as c, open(tmp + "/daq.csv", "w", encoding="utf-8-sig") as d:
    c.write("time_s,frame,seat\n")
    d.write("Device,accelerometer logger (simulated)\nSample rate,500 Hz\nOperator,test\n\n")
    d.write('"Time (s)","Frame (g)","Seat (g)"\n')
    for i, r in enumerate(rows):
        fr, se = float(r[fi]), float(r[si]) + random.gauss(0, 0.05)
        c.write("%.6f,%.17g,%.17g\n" % (i / 500, fr, se))
        d.write("%.6f,%.17g,%.17g\n" % (i / 500, 1 + fr / g, 1 + se / g))
EOF
# the clean file's channels are frame and seat: named so
expect "estimate clean" 0 "$WCFIT" estimate "$tmp/clean.csv" --input frame --response seat --segment 4 --fmax 30 -o "$tmp/est_clean.csv" --psd "$tmp/psd_clean.csv"
expect "estimate daq" 0 "$WCFIT" estimate "$tmp/daq.csv" --input Frame --response Seat --segment 4 --fmax 30 --observable seat_transmissibility -o "$tmp/est_daq.csv" --psd "$tmp/psd_daq.csv"
same_rows "$tmp/est_clean.csv" "$tmp/est_daq.csv" 1e-9 && ok || bad "the DAQ file's estimate differs from the clean one's"
expect "estimate, --detrend none" 0 "$WCFIT" estimate "$tmp/daq.csv" --input Frame --response Seat --segment 4 --fmax 30 --detrend none -o "$tmp/est_none.csv"
grep -q "^# warning: .*daq.csv: channel Frame has a mean of 9.80.* m/s^2 (an offset), which --detrend none leaves in" "$tmp/est_none.csv" && ok || bad "--detrend none: the offset not warned of"
same_rows "$tmp/psd_clean.csv" "$tmp/psd_daq.csv" 1e-9 && ok || bad "the DAQ file's PSD differs from the clean one's"
# fit: the same values, and the model's own cushion within its intervals
for f in clean daq; do
    expect "fit $f" 0 "$WCFIT" fit "$foam" "$tmp/est_$f.csv" --format csv
    grep -E '^(cushion\.[kc]|epsilon|chi2|lack_of_fit),' "$tmp/out" >"$tmp/fit_$f.csv"
done
[ "$(wc -l <"$tmp/fit_clean.csv")" -eq 5 ] && same_rows "$tmp/fit_clean.csv" "$tmp/fit_daq.csv" 1e-6 && ok || bad "fits differ: $(cat "$tmp/fit_clean.csv" "$tmp/fit_daq.csv")"
# the model that made the data describes them: no lack of fit, and the
# paper's cushion (k 183200, c 1689) within 3 standard errors
[ "$(value "$tmp/fit_clean.csv" lack_of_fit)" = 0 ] && ok || bad "the right model flagged: $(cat "$tmp/fit_clean.csv")"
awk -F, '$1 == "cushion.k" { k = $2; ks = $3 } $1 == "cushion.c" { c = $2; cs = $3 }
    END { d = k - 183200; e = c - 1689; exit !(ks > 0 && cs > 0 && d * d <= 9 * ks * ks && e * e <= 9 * cs * cs) }' "$tmp/fit_clean.csv" && ok || bad "k, c not recovered: $(cat "$tmp/fit_clean.csv")"
# the estimate's whole band, to the Nyquist frequency: said
expect "estimate to Nyquist" 0 "$WCFIT" estimate "$tmp/clean.csv" --input frame --response seat --segment 4 -o "$tmp/est_all.csv"
expect "fit to Nyquist" 0 "$WCFIT" fit "$foam" "$tmp/est_all.csv"
grep -q "^warning: .*est_all.csv reaches 249.8 Hz, 4.0 times the model's highest natural frequency (61.78 Hz)" "$tmp/out" && ok || bad "no warning of the band: $(grep -E 'warning|verdict' "$tmp/out")"
# evaluate: every value equal but the offset the DAQ file's 1 g is
for f in clean daq; do
    expect "evaluate $f" 0 "$WCFIT" evaluate "$tmp/$f.csv" --seat "$([ $f = clean ] && echo seat || echo Seat)" --floor "$([ $f = clean ] && echo frame || echo Frame)" --format csv
    grep -v offset_ms2 "$tmp/out" | sed 's/^[^,]*,//; s/^Seat,/seat,/; s/^Frame,/frame,/' | grep -v '^channel' >"$tmp/ev_$f.csv"
done
[ -s "$tmp/ev_clean.csv" ] && same_rows "$tmp/ev_clean.csv" "$tmp/ev_daq.csv" 1e-9 && ok || bad "evaluate differs: $(paste -d' ' "$tmp/ev_clean.csv" "$tmp/ev_daq.csv" | head)"
off=$(awk -F, '$2 == "seat" && $3 == "offset_ms2" { print $4 }' "$tmp/out")
close "$off" 9.80665 1e-3 && ok || bad "the offset removed: '$off'"
expect "evaluate table" 0 "$WCFIT" evaluate "$tmp/daq.csv" --channel Seat
grep -q 'm/s^2 converted from g' "$tmp/out" && grep -q 'offset 9.80.* removed before weighting' "$tmp/out" && ok || bad "the table says the conversion and the offset: $(cat "$tmp/out")"
# seat: the frame's PSD applied at the frame, both the same
for f in clean daq; do
    expect "seat $f" 0 "$WCFIT" seat "$foam" --drive frame --psd "$tmp/psd_$f.csv" --fmin 0.5 --fmax 30 --format csv
    grep -v '^#' "$tmp/out" >"$tmp/seat_$f.csv"
done
same_rows "$tmp/seat_clean.csv" "$tmp/seat_daq.csv" 1e-9 && ok || bad "seat differs"
expect "a frame PSD at the ground" 2 "$WCFIT" seat "$foam" --psd "$tmp/psd_daq.csv" --fmin 0.5 --fmax 30
grep -q "measured on channel Frame, not at the ground" "$tmp/err" && ok || bad "frame PSD: $(cat "$tmp/err")"
# respond: the 1 g is no motion
expect "respond daq" 0 "$WCFIT" respond "$foam" --at frame --input "$tmp/daq.csv:Frame" --select seat -o "$tmp/r_daq.csv"
expect "respond clean" 0 "$WCFIT" respond "$foam" --at frame --input "$tmp/clean.csv:frame" --select seat -o "$tmp/r_clean.csv"
grep -q '^# offset: the input.s mean, 9.80' "$tmp/r_daq.csv" && ok || bad "respond says the offset"
sed 's/,Frame$/,frame/' "$tmp/r_daq.csv" >"$tmp/r_daq2.csv"
same_rows "$tmp/r_clean.csv" "$tmp/r_daq2.csv" 1e-8 && ok || bad "respond differs"

# the options for files that do not say: --units, --rate, --skip
awk -F, 'NR > 1 { print $2 "," $3 }' "$tmp/clean.csv" | sed '1i frame,seat' >"$tmp/norate.csv"
expect "no rate" 2 "$WCFIT" evaluate "$tmp/norate.csv" --channel seat
grep -q 'the sample rate is unknown; give the rate (--rate HZ)' "$tmp/err" && ok || bad "no rate: $(cat "$tmp/err")"
expect "--rate" 0 "$WCFIT" evaluate "$tmp/norate.csv" --channel seat --rate 500 --format csv
grep -v offset "$tmp/out" | grep '^[^,]*,seat,' | cut -d, -f2- >"$tmp/a"
awk -F, 'NR > 5 { print $2 "," $3 }' "$tmp/daq.csv" | sed '1i frame,seat' >"$tmp/nounits.csv"
expect "--units g" 0 "$WCFIT" evaluate "$tmp/nounits.csv" --channel seat --rate 500 --units g --format csv
grep -v offset "$tmp/out" | grep '^[^,]*,seat,' | cut -d, -f2- >"$tmp/b"
same_rows "$tmp/a" "$tmp/b" 1e-9 && ok || bad "--units g: $(paste -d' ' "$tmp/a" "$tmp/b" | head -3)"
expect "unknown --units" 2 "$WCFIT" evaluate "$tmp/nounits.csv" --channel seat --rate 500 --units V
grep -q "^wcfit: --units: unknown units 'V' (known: acceleration in m/s^2, g" "$tmp/err" && ok || bad "--units V: $(cat "$tmp/err")"
printf '# units: furlongs\ntime_s,seat\n' >"$tmp/furl.csv"; tail -n +2 "$tmp/clean.csv" | cut -d, -f1,3 >>"$tmp/furl.csv"
expect "unknown units line" 2 "$WCFIT" evaluate "$tmp/furl.csv" --channel seat
grep -q "furl.csv:1:10: unknown units 'furlongs'" "$tmp/err" && ok || bad "units line: $(cat "$tmp/err")"
{ echo "a,b,c"; echo "d,e,f"; cat "$tmp/clean.csv"; } >"$tmp/two.csv"
expect "--skip 2" 0 "$WCFIT" evaluate "$tmp/two.csv" --channel seat --skip 2
expect "--skip 1" 2 "$WCFIT" evaluate "$tmp/two.csv" --channel seat --skip 1
# a time column printed with too few decimals for its rate
awk -F, 'NR == 1 { print "time,seat"; next } NR < 3000 { printf "%.2f,%s\n", (NR - 2) / 512, $3 }' "$tmp/clean.csv" >"$tmp/coarse.csv"
expect "coarse time" 2 "$WCFIT" evaluate "$tmp/coarse.csv" --channel seat --weighting none
grep -q "the time column is printed with 2 decimals, too few for its 51[0-9.]* Hz .*give the rate, about 51[0-9.]* Hz (--rate HZ)" "$tmp/err" && ok || bad "coarse: $(cat "$tmp/err")"
expect "coarse time, --rate" 0 "$WCFIT" evaluate "$tmp/coarse.csv" --channel seat --weighting none --rate 512

# no right answer: refused, with the run and the channel
awk -F, 'NR == 1 { print; next } { print $1 "," $2 ",0.5" }' "$tmp/clean.csv" >"$tmp/dead.csv"
expect "dead response" 2 "$WCFIT" estimate "$tmp/clean.csv" "$tmp/dead.csv" --input frame --response seat --segment 4
grep -q "dead.csv: channel seat is constant" "$tmp/err" && ok || bad "dead: $(cat "$tmp/err")"
expect "dead channel evaluated" 2 "$WCFIT" evaluate "$tmp/dead.csv" --channel seat
grep -q "dead.csv: channel seat is constant" "$tmp/err" && ok || bad "dead evaluate: $(cat "$tmp/err")"
expect "one segment" 2 "$WCFIT" estimate "$tmp/clean.csv" --input frame --response seat --segment 120
grep -q "^wcfit: --segment: 1 segment of 60000 samples in all the runs: an estimate averages at least 2" "$tmp/err" && ok || bad "one segment: $(cat "$tmp/err")"
expect "few averages" 0 "$WCFIT" estimate "$tmp/clean.csv" --input frame --response seat --segment 30 --fmax 30 -o "$tmp/few.csv"
grep -q '^# warning: [0-9.]* equivalent averages (fewer than 8)' "$tmp/few.csv" && ok || bad "few averages not in the header"
expect "fit repeats it" 0 "$WCFIT" fit "$foam" "$tmp/few.csv"
grep -q '^warning: .*few.csv: [0-9.]* equivalent averages' "$tmp/out" && ok || bad "fit does not repeat it: $(grep warning "$tmp/out")"
awk -F, 'NR == 1 { print; next } NR < 300 { print }' "$tmp/clean.csv" >"$tmp/short.csv"
expect "short: MTVV undefined" 0 "$WCFIT" evaluate "$tmp/short.csv" --channel seat --format csv
! grep -qi nan "$tmp/out" && ! grep -q mtvv "$tmp/out" && grep -q 'MTVV undefined: the recording (0.596 s)' "$tmp/err" && ok || bad "short: $(cat "$tmp/out" "$tmp/err")"
mkfifo "$tmp/fifo"
expect "a FIFO" 2 timeout 10 "$WCFIT" evaluate "$tmp/fifo" --channel seat
grep -q "fifo: not a regular file" "$tmp/err" && ok || bad "FIFO: $(cat "$tmp/err")"
printf 'MATLAB 5.0 MAT-file, Platform: GLNXA64\000\000\001\002' >"$tmp/rec.mat"
expect "a .mat file" 2 "$WCFIT" estimate "$tmp/rec.mat" --input frame --response seat
grep -q "rec.mat: a MATLAB .mat file: not read" "$tmp/err" && ok || bad ".mat: $(cat "$tmp/err")"
# the estimate's observable is its channel's: a model without it says how
expect "observable not in the model" 2 "$WCFIT" fit "$foam" "$tmp/est_daq.csv" --observable nosuch
sed 's/^# observable: .*/# observable: Seat_transmissibility/' "$tmp/est_daq.csv" >"$tmp/est_obs.csv"
expect "the data's observable" 2 "$WCFIT" fit "$foam" "$tmp/est_obs.csv"
grep -q "unknown observable 'Seat_transmissibility' (model has: seat_transmissibility; or name a mass): --observable NAME fits the data as the model's NAME" "$tmp/err" && ok || bad "observable: $(cat "$tmp/err")"
# outputs: all or none; {} with one response
expect "{} with one response" 0 "$WCFIT" estimate "$tmp/clean.csv" --input frame --response seat --segment 4 -o "$tmp/e_{}.csv"
[ -f "$tmp/e_seat.csv" ] && [ ! -e "$tmp/e_{}.csv" ] && ok || bad "{}: $(ls "$tmp")"
rm -f "$tmp/e_seat.csv"
expect "all or none" 2 "$WCFIT" estimate "$tmp/clean.csv" --input frame --response seat --segment 4 -o "$tmp/e_{}.csv" --psd "$tmp/no/such/dir/psd.csv"
[ ! -e "$tmp/e_seat.csv" ] && ok || bad "an estimate was written though the PSD was refused"
# names with a comma, a quote, a newline, and not UTF-8: CSV quoted (RFC
# 4180), comments on one line, JSON valid
odd=$(printf 'a,b "c"\nd\351.csv')
cp "$tmp/clean.csv" "$tmp/$odd"
expect "odd name: evaluate csv" 0 "$WCFIT" evaluate "$tmp/$odd" --channel seat --format csv
"$py" -c "
import csv, sys
rows = list(csv.reader(open('$tmp/out', encoding='latin-1', newline='')))
sys.exit(not (len(rows) > 2 and all(len(r) == 4 for r in rows) and rows[1][0].endswith('a,b \"c\"\nd\xe9.csv')))
" && ok || bad "odd name in evaluate's CSV: $(head -c 300 "$tmp/out")"
expect "odd name: evaluate json" 0 "$WCFIT" evaluate "$tmp/$odd" --channel seat --format json
"$py" -c "
import json, sys
for l in open('$tmp/out', 'rb'):
    if l.strip():
        json.loads(l.decode('utf-8'))
" && ok || bad "odd name in evaluate's JSON: $(head -c 300 "$tmp/out")"
expect "odd name: estimate" 0 "$WCFIT" estimate "$tmp/$odd" --input frame --response seat --segment 4 --fmax 30 -o "$tmp/odd_est.csv"
[ "$(grep -c '^# source: ' "$tmp/odd_est.csv")" = 1 ] && grep -q 'a,b "c"\\x0Ad' "$tmp/odd_est.csv" && ok || bad "odd name in the estimate's comment: $(grep source "$tmp/odd_est.csv")"
expect "odd name: fit reads it" 0 "$WCFIT" fit "$top_srcdir/params/foam.yaml" "$tmp/odd_est.csv" --format json
"$py" -c "import json; json.loads(open('$tmp/out', 'rb').read().decode('utf-8'))" && ok || bad "fit json with an odd source"
# a PSD that says the mass it stands for (--at): applied there, refused
# elsewhere
expect "estimate --psd --at frame" 0 "$WCFIT" estimate "$tmp/clean.csv" --input frame --response seat --segment 4 --fmax 30 --psd "$tmp/psd_at.csv" --at frame -o "$tmp/e_at.csv"
grep -q '^# at: frame$' "$tmp/psd_at.csv" && ok || bad "no '# at:' line: $(head -n 6 "$tmp/psd_at.csv")"
expect "seat at the mass" 0 "$WCFIT" seat "$foam" --drive frame --psd "$tmp/psd_at.csv" --fmin 0.5 --fmax 30
expect "seat at the ground" 2 "$WCFIT" seat "$foam" --psd "$tmp/psd_at.csv" --fmin 0.5 --fmax 30
grep -q "the PSD stands for the motion of frame ('# at: frame'), but the model is driven at the ground: drive frame for it to be applied there (--drive MASS)" "$tmp/err" && ok || bad "at the ground: $(cat "$tmp/err")"
sed 's/^# at: frame$/# at: pelvis/' "$tmp/psd_at.csv" >"$tmp/psd_pelvis.csv"
expect "seat at another mass" 2 "$WCFIT" seat "$foam" --drive frame --psd "$tmp/psd_pelvis.csv" --fmin 0.5 --fmax 30
grep -q "the PSD stands for the motion of pelvis ('# at: pelvis'), but the model is driven at frame: drive pelvis" "$tmp/err" && ok || bad "at another mass: $(cat "$tmp/err")"
expect "--at without --psd" 2 "$WCFIT" estimate "$tmp/clean.csv" --input frame --response seat --at frame
finish

#!/bin/sh
# sweep.sh: whole-command tests of wcfit sweep and merge: shards merge to
# the unsharded output byte for byte, threads do not change rows, samples
# are reproducible, sweep-parallel resumes, bad arguments exit 2.
set -u
. "${top_srcdir:?}/tests/lib.sh"
model="$top_srcdir/params/foam.yaml"

kc="--vary cushion.k=1e4:1e6:17:log --vary cushion.c=1e2:1e4:11:log"

# shellcheck disable=SC2086
expect "sweep" 0 "$WCFIT" sweep "$model" $kc -o "$tmp/all.csv"
[ "$(hdr "$tmp/all.csv")" = "point,cushion.k,cushion.c,seat_transmissibility_peak,seat_transmissibility_freq_hz,seat_transmissibility_phase_deg,f1_hz" ] && ok || bad "header: $(hdr "$tmp/all.csv")"
[ "$(nrows "$tmp/all.csv")" -eq $((17 * 11)) ] && ok || bad "rows: $(nrows "$tmp/all.csv")"
[ ! -s "$tmp/err" ] && ok || bad "stderr not silent without a terminal: $(cat "$tmp/err")"
grep -v '^#' "$tmp/all.csv" | awk -F, 'NR == 2 { exit !($2 == 10000 && $3 == 100) } '  && ok || bad "first point"
awk -F, 'END { exit !($2 == 1000000 && $3 == 10000 && $1 == 186) }' "$tmp/all.csv" && ok || bad "last point"
# the nominal point: the model's value of each axis, after --set
grep -q '^# nominal: cushion.k=183200 cushion.c=1689$' "$tmp/all.csv" && ok || bad "nominal: $(grep nominal "$tmp/all.csv")"
# shellcheck disable=SC2086
expect "sweep --set" 0 "$WCFIT" sweep "$model" $kc --set cushion.k=2.5e5 --set occupant.body_mass=60 --vary occupant.body_mass=50:70:2 --identity
grep -q '^# nominal: cushion.k=250000 cushion.c=1689 occupant.body_mass=60$' "$tmp/out" && ok || bad "nominal after --set: $(grep nominal "$tmp/out")"

# a fractional cushion: its k, c and alpha by the low-rank path (the
# springpot's change is rank one at each frequency), as --method direct
frac="$top_srcdir/params/foam_fractional.yaml"
for ax in "cushion.k=5e4:5e5:4:log --vary cushion.alpha=0.3:1:3" "cushion.c=1e3:1e4:3:log --vary pelvis_seat.k=1e4:5e4:3"; do
    # shellcheck disable=SC2086
    expect "fractional sweep" 0 "$WCFIT" sweep "$frac" --vary $ax -o "$tmp/fr1.csv"
    # shellcheck disable=SC2086
    expect "fractional sweep, direct" 0 "$WCFIT" sweep "$frac" --vary $ax --method direct -o "$tmp/fr2.csv"
    grep -v '^#' "$tmp/fr1.csv" >"$tmp/fr1.rows"
    grep -v '^#' "$tmp/fr2.csv" >"$tmp/fr2.rows"
    same_rows "$tmp/fr1.rows" "$tmp/fr2.rows" 1e-10 && ok || bad "fractional sweep $ax: fast and direct differ"
done
# alpha = 1 is the paper's dashpot
expect "alpha 1" 0 "$WCFIT" sweep "$frac" --set cushion.alpha=1 --vary cushion.c=1689:1689:1 -o "$tmp/a1.csv"
expect "kelvin" 0 "$WCFIT" sweep "$model" --vary cushion.c=1689:1689:1 -o "$tmp/kel.csv"
grep -v '^#' "$tmp/a1.csv" | cut -d, -f3- >"$tmp/a1.rows"
grep -v '^#' "$tmp/kel.csv" | cut -d, -f3- >"$tmp/k1.rows"
same_rows "$tmp/a1.rows" "$tmp/k1.rows" 1e-12 && ok || bad "alpha 1 differs from the dashpot"

# threads do not change a byte
# shellcheck disable=SC2086
expect "one thread" 0 "$WCFIT" sweep "$model" $kc --threads 1
cmp -s "$tmp/out" "$tmp/all.csv" && ok || bad "--threads 1 differs"
# shellcheck disable=SC2086
expect "three threads" 0 "$WCFIT" sweep "$model" $kc --threads 3
cmp -s "$tmp/out" "$tmp/all.csv" && ok || bad "--threads 3 differs"
# the direct path gives the same numbers (to 1e-10: the printed 12 digits
# may differ in the last by rounding)
# shellcheck disable=SC2086
expect "direct" 0 "$WCFIT" sweep "$model" $kc --method direct
grep -v '^#' "$tmp/out" >"$tmp/direct.rows"
grep -v '^#' "$tmp/all.csv" >"$tmp/all.rows"
same_rows "$tmp/direct.rows" "$tmp/all.rows" 1e-10 && ok || bad "--method direct differs"
grep -q '^# method: direct$' "$tmp/out" && ok || bad "the method is not in the identity"

# shards, merged, equal the unsharded output byte for byte
for i in 0 1 2 3; do
    # shellcheck disable=SC2086
    expect "shard $i" 0 "$WCFIT" sweep "$model" $kc --shard "$i/4" -o "$tmp/shard$i.csv"
done
expect "merge" 0 "$WCFIT" merge "$tmp/shard2.csv" "$tmp/shard0.csv" "$tmp/shard3.csv" "$tmp/shard1.csv" -o "$tmp/merged.csv"
cmp -s "$tmp/merged.csv" "$tmp/all.csv" && ok || bad "merged shards differ from the unsharded sweep"
expect "merge, a shard missing" 2 "$WCFIT" merge "$tmp/shard0.csv" "$tmp/shard1.csv" "$tmp/shard3.csv"
grep -q 'shard 2/4 is missing' "$tmp/err" && ok || bad "missing-shard message: $(cat "$tmp/err")"
expect "merge, a shard twice" 2 "$WCFIT" merge "$tmp/shard0.csv" "$tmp/shard0.csv"
grep -q 'are both shard 0/4' "$tmp/err" && ok || bad "duplicate message: $(cat "$tmp/err")"
expect "sweep other axes" 0 "$WCFIT" sweep "$model" --vary pelvis.m=20:30:3 -o "$tmp/other.csv"
expect "merge, headers differ" 2 "$WCFIT" merge "$tmp/all.csv" "$tmp/other.csv"
expect "merge, not a sweep" 2 "$WCFIT" merge "$model"

# samples are fixed by the seed
expect "lhs" 0 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:log --vary cushion.c=100:1000 --lhs 40 --seed 5
cp "$tmp/out" "$tmp/lhs5.csv"
[ "$(nrows "$tmp/lhs5.csv")" -eq 40 ] && ok || bad "lhs rows"
expect "lhs again" 0 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:log --vary cushion.c=100:1000 --lhs 40 --seed 5 --threads 2
cmp -s "$tmp/out" "$tmp/lhs5.csv" && ok || bad "same seed, different sample"
expect "lhs other seed" 0 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:log --vary cushion.c=100:1000 --lhs 40 --seed 6
cmp -s "$tmp/out" "$tmp/lhs5.csv" && bad "other seed, same sample" || ok
expect "random" 0 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:log --random 10 --observable seat
hdr "$tmp/out" | grep -q '^point,cushion.k,seat_peak,seat_freq_hz,seat_phase_deg,f1_hz$' && ok || bad "--observable mass header"

# scripts/sweep-parallel: shards in parallel, resumable, merged
sp="$top_srcdir/scripts/sweep-parallel"
# shellcheck disable=SC2086
expect "sweep-parallel" 0 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 3 "$tmp/sp" "$model" $kc
cmp -s "$tmp/sp/sweep.csv" "$tmp/all.csv" && ok || bad "sweep-parallel output differs"
rm "$tmp/sp/shard-1-of-3.csv"
touch -d '2001-01-01' "$tmp/sp/shard-0-of-3.csv"
rm -f "$tmp/sp/joblog"
# shellcheck disable=SC2086
expect "sweep-parallel resume" 0 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 3 "$tmp/sp" "$model" $kc
[ -f "$tmp/sp/shard-1-of-3.csv" ] && ok || bad "missing shard not redone"
[ "$(date -r "$tmp/sp/shard-0-of-3.csv" +%Y)" = 2001 ] && ok || bad "finished shard was redone"
cmp -s "$tmp/sp/sweep.csv" "$tmp/all.csv" && ok || bad "resumed output differs"
# an OUTDIR of another sweep is refused, with what differs; --fresh redoes it
# shellcheck disable=SC2086
expect "sweep-parallel, other ranges" 2 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 3 "$tmp/sp" "$model" --vary cushion.k=1e4:1e6:5:log --vary cushion.c=1e2:1e4:11:log
grep -q "holds another sweep" "$tmp/err" && grep -q "now: # axes: cushion.k=10000:1e+06:5:log" "$tmp/err" && ok || bad "other-sweep message: $(cat "$tmp/err")"
cmp -s "$tmp/sp/sweep.csv" "$tmp/all.csv" && ok || bad "a refused re-run changed sweep.csv"
[ "$(sed -n 3p "$tmp/sp/args")" = "cushion.k=1e4:1e6:17:log" ] && ok || bad "a refused re-run rewrote OUTDIR/args"
expect "sweep-parallel, other --set" 2 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 3 "$tmp/sp" "$model" $kc --set cushion.k=1e5
grep -q "now: # model: sha256:" "$tmp/err" && ok || bad "model message: $(cat "$tmp/err")"
# shellcheck disable=SC2086
expect "sweep-parallel --fresh" 0 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 3 --fresh "$tmp/sp" "$model" --vary cushion.k=1e4:1e6:5:log --vary cushion.c=1e2:1e4:11:log
# shellcheck disable=SC2086
"$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:5:log --vary cushion.c=1e2:1e4:11:log >"$tmp/five.csv"
cmp -s "$tmp/sp/sweep.csv" "$tmp/five.csv" && ok || bad "--fresh output differs"
# a shard file of another sweep (identity file gone) is refused by wcfit
rm "$tmp/sp/identity"
cp "$tmp/shard1.csv" "$tmp/sp/shard-1-of-3.csv"
# shellcheck disable=SC2086
expect "sweep-parallel, foreign shard" 2 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 3 "$tmp/sp" "$model" --vary cushion.k=1e4:1e6:5:log --vary cushion.c=1e2:1e4:11:log
grep -q "shard-1-of-3.csv is another sweep than this one" "$tmp/err" && ok || bad "foreign shard message: $(cat "$tmp/err")"
# with no identity file, nothing unproven is removed: another sweep's
# merged file and its shards of another -n stay, and the run is refused
mkdir "$tmp/other"
cp "$tmp/shard1.csv" "$tmp/other/shard-0-of-5.csv"
cp "$tmp/all.csv" "$tmp/other/sweep.csv"
expect "no identity, another's merged file" 2 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 3 "$tmp/other" "$model" --vary cushion.k=1e4:1e6:5:log --vary cushion.c=1e2:1e4:11:log
grep -q "has no identity file of this sweep and its sweep.csv is another sweep's" "$tmp/err" && cmp -s "$tmp/other/sweep.csv" "$tmp/all.csv" && ok || bad "another's sweep.csv: $(cat "$tmp/err")"
rm "$tmp/other/sweep.csv"
expect "no identity, another's shard" 2 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 3 "$tmp/other" "$model" --vary cushion.k=1e4:1e6:5:log --vary cushion.c=1e2:1e4:11:log
grep -q "shard-0-of-5.csv is not this sweep's: it is not removed" "$tmp/err" && cmp -s "$tmp/other/shard-0-of-5.csv" "$tmp/shard1.csv" && ok || bad "another's shard: $(cat "$tmp/err")"
# a truncated shard is redone
rm "$tmp/sp/shard-1-of-3.csv"
expect "sweep-parallel after removal" 0 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 3 "$tmp/sp" "$model" --vary cushion.k=1e4:1e6:5:log --vary cushion.c=1e2:1e4:11:log
head -c 700 "$tmp/sp/shard-2-of-3.csv" >"$tmp/cut" && mv "$tmp/cut" "$tmp/sp/shard-2-of-3.csv"
expect "sweep-parallel, truncated shard" 0 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 3 "$tmp/sp" "$model" --vary cushion.k=1e4:1e6:5:log --vary cushion.c=1e2:1e4:11:log
cmp -s "$tmp/sp/sweep.csv" "$tmp/five.csv" && ok || bad "truncated shard not redone"
# run again with another -n: the 3 shards of before are removed, said so
expect "sweep-parallel, -n 2 after -n 3" 0 env WCFIT="$WCFIT" bash "$sp" -j 2 -n 2 "$tmp/sp" "$model" --vary cushion.k=1e4:1e6:5:log --vary cushion.c=1e2:1e4:11:log
grep -q "removed 3 shard file(s) of an earlier run in 3 shards" "$tmp/err" && ok || bad "-n 2 after 3: $(cat "$tmp/err")"
[ "$(cd "$tmp/sp" && ls shard-*.csv | tr '\n' ' ')" = "shard-0-of-2.csv shard-1-of-2.csv " ] && cmp -s "$tmp/sp/sweep.csv" "$tmp/five.csv" &&
    ok || bad "-n 2 after 3: $(ls "$tmp/sp")"
expect "sweep-parallel, bad arguments" 2 env WCFIT="$WCFIT" bash "$sp" -n 3 "$tmp/sp2" "$model" --vary cushion.q=1:2:3
[ ! -e "$tmp/sp2/args" ] && ok || bad "bad arguments wrote OUTDIR"

# the Slurm tasks, by hand: 0- and 1-based arrays give the same shard
# shellcheck disable=SC2086
expect "sweep-slurm task" 0 env WCFIT="$WCFIT" SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=4 bash "$top_srcdir/scripts/sweep-slurm" "$tmp/sl" "$model" $kc
cmp -s "$tmp/sl/shard-2-of-4.csv" "$tmp/shard2.csv" && ok || bad "slurm shard differs"
rm "$tmp/sl/shard-2-of-4.csv"
# shellcheck disable=SC2086
expect "sweep-slurm task, 1-based" 0 env WCFIT="$WCFIT" SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=4 SLURM_ARRAY_TASK_COUNT=4 bash "$top_srcdir/scripts/sweep-slurm" "$tmp/sl" "$model" $kc
cmp -s "$tmp/sl/shard-2-of-4.csv" "$tmp/shard2.csv" && ok || bad "1-based slurm shard differs"
# shellcheck disable=SC2086
expect "sweep-slurm task, ids with a step" 2 env WCFIT="$WCFIT" SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=6 SLURM_ARRAY_TASK_STEP=2 SLURM_ARRAY_TASK_COUNT=4 bash "$top_srcdir/scripts/sweep-slurm" "$tmp/sl" "$model" $kc
for i in 0 1 3; do cp "$tmp/shard$i.csv" "$tmp/sl/shard-$i-of-4.csv"; done
expect "sweep-slurm merge" 0 env WCFIT="$WCFIT" bash "$top_srcdir/scripts/sweep-slurm" merge "$tmp/sl" 4
cmp -s "$tmp/sl/sweep.csv" "$tmp/all.csv" && ok || bad "slurm merge differs"

# merge refuses what is not one whole sweep
# shellcheck disable=SC2086
"$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:17:log --vary cushion.c=1e2:1e4:12:log --shard 1/4 -o "$tmp/other1.csv"
expect "merge, shards of two sweeps" 2 "$WCFIT" merge "$tmp/shard0.csv" "$tmp/other1.csv" "$tmp/shard2.csv" "$tmp/shard3.csv"
grep -q "other1.csv is another sweep than .*shard0.csv: '# axes: .*:12:log' differs" "$tmp/err" && ok || bad "two-sweeps message: $(cat "$tmp/err")"
# shellcheck disable=SC2086
"$WCFIT" sweep "$model" $kc --set cushion.k=2e5 --shard 1/4 -o "$tmp/set1.csv"
expect "merge, shards of two models" 2 "$WCFIT" merge "$tmp/shard0.csv" "$tmp/set1.csv" "$tmp/shard2.csv" "$tmp/shard3.csv"
grep -q "'# model: sha256:" "$tmp/err" && ok || bad "two-models message: $(cat "$tmp/err")"
# shellcheck disable=SC2086
"$WCFIT" sweep "$model" $kc --shard 1/3 -o "$tmp/third1.csv"
expect "merge, two splits" 2 "$WCFIT" merge "$tmp/shard0.csv" "$tmp/third1.csv"
grep -q "shards of one split" "$tmp/err" && ok || bad "split message: $(cat "$tmp/err")"
head -c 1500 "$tmp/shard1.csv" >"$tmp/cut1.csv"
expect "merge, a shard cut mid-row" 2 "$WCFIT" merge "$tmp/shard0.csv" "$tmp/cut1.csv" "$tmp/shard2.csv" "$tmp/shard3.csv"
grep -q "cut1.csv: shard 1/4 is incomplete" "$tmp/err" && ok || bad "truncated message: $(cat "$tmp/err")"
head -n 21 "$tmp/shard1.csv" >"$tmp/rows1.csv"
expect "merge, a shard cut at a row" 2 "$WCFIT" merge "$tmp/shard0.csv" "$tmp/rows1.csv" "$tmp/shard2.csv" "$tmp/shard3.csv"
kept=$(grep -v '^#' "$tmp/rows1.csv" | awk 'NR > 1' | wc -l)
grep -q "rows1.csv: shard 1/4 is incomplete ($kept of its 47 rows)" "$tmp/err" && ok || bad "short message: $(cat "$tmp/err")"
sed '16s/,[^,]*$/,x/' "$tmp/shard1.csv" >"$tmp/badval.csv"
expect "merge, a bad value" 2 "$WCFIT" merge "$tmp/shard0.csv" "$tmp/badval.csv" "$tmp/shard2.csv" "$tmp/shard3.csv"
grep -q "badval.csv:16: field 7 'x' is not a finite number" "$tmp/err" && ok || bad "bad value message: $(cat "$tmp/err")"
sed '16s/,[^,]*$//' "$tmp/shard1.csv" >"$tmp/short.csv"
expect "merge, a short row" 2 "$WCFIT" merge "$tmp/shard0.csv" "$tmp/short.csv" "$tmp/shard2.csv" "$tmp/shard3.csv"
grep -q "short.csv:16: 6 fields where the header has 7" "$tmp/err" && ok || bad "short row message: $(cat "$tmp/err")"
grep -v '^# shard' "$tmp/shard1.csv" | grep -v '^# wcfit sweep' >"$tmp/old.csv"
expect "merge, not a wcfit sweep file" 2 "$WCFIT" merge "$tmp/old.csv"
# a shard with no points is valid, and merges
expect "empty shard" 0 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:3 --shard 5/10 -o "$tmp/e5.csv"
[ "$(nrows "$tmp/e5.csv")" -eq 0 ] && grep -q '^# shard: 5/10 (0 points)$' "$tmp/e5.csv" && ok || bad "empty shard file"
for i in 0 1 2 3 4 6 7 8 9; do "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:3 --shard "$i/10" -o "$tmp/e$i.csv"; done
"$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:3 -o "$tmp/e.csv"
expect "merge with empty shards" 0 "$WCFIT" merge "$tmp"/e[0-9].csv -o "$tmp/em.csv"
cmp -s "$tmp/em.csv" "$tmp/e.csv" && ok || bad "merge with empty shards differs"
# --resume: a complete shard is kept, another sweep's file refused
touch -d '2001-01-01' "$tmp/e5.csv" "$tmp/e1.csv"
expect "resume, complete" 0 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:3 --shard 1/10 --resume -o "$tmp/e1.csv"
[ "$(date -r "$tmp/e1.csv" +%Y)" = 2001 ] && ok || bad "a complete shard was redone"
expect "resume, another sweep" 2 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:4 --shard 1/10 --resume -o "$tmp/e1.csv"
grep -q -- "--resume: .*e1.csv is another sweep than this one: '# axes: cushion.k=10000:1e+06:3' differs from '# axes: cushion.k=10000:1e+06:4'.*(--fresh replaces it)" "$tmp/err" && ok || bad "resume message: $(cat "$tmp/err")"
expect "resume, another shard" 2 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:3 --shard 2/10 --resume -o "$tmp/e1.csv"
expect "resume --fresh" 0 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:4 --shard 1/10 --resume --fresh -o "$tmp/e1.csv"
grep -q "cushion.k=10000:1e+06:4" "$tmp/e1.csv" && ok || bad "--fresh did not replace"
expect "resume, not a sweep file" 2 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:3 --resume -o "$tmp/old.csv"
expect "resume without -o" 2 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:3 --resume
# the model's identity is of the resolved model: same values, same sha
"$WCFIT" sweep "$model" --vary cushion.c=1:2:2 --identity >"$tmp/id1"
"$WCFIT" sweep "$model" --vary cushion.c=1:2:2 --set cushion.k=183200 --identity >"$tmp/id2"
"$WCFIT" sweep "$model" --vary cushion.c=1:2:2 --set cushion.k=183201 --identity >"$tmp/id3"
cmp -s "$tmp/id1" "$tmp/id2" && ok || bad "same values, other sha"
cmp -s "$tmp/id1" "$tmp/id3" && bad "other values, same sha" || ok

# killed midway: no partial output and no temporary file; a re-run completes
big="--vary cushion.k=1e4:1e6:400:log --vary cushion.c=1e2:1e4:400:log --method direct --threads 1 --quiet"
# shellcheck disable=SC2086
"$WCFIT" sweep "$model" $big -o "$tmp/killed.csv" &
pid=$!
sleep 1
kill -TERM "$pid"
wait "$pid"
rc=$?
[ "$rc" -ne 0 ] && ok || bad "the killed sweep exited 0"
[ ! -e "$tmp/killed.csv" ] && ok || bad "a killed sweep left its output"
[ -z "$(ls "$tmp" | grep 'killed.csv.tmp')" ] && ok || bad "a killed sweep left a temporary file"
# shellcheck disable=SC2086
expect "re-run after kill" 0 "$WCFIT" sweep "$model" $kc -o "$tmp/killed.csv"
cmp -s "$tmp/killed.csv" "$tmp/all.csv" && ok || bad "re-run output differs"

# a ready study: CSV, and PNG heat maps when gnuplot is there
expect "experiment" 0 env WCFIT="$WCFIT" sh "$top_srcdir/experiments/cushion_kc_map.sh" "$tmp/exp"
[ "$(nrows "$tmp/exp/kc.csv")" -eq 3600 ] && ok || bad "experiment CSV rows"
if command -v gnuplot >/dev/null 2>&1; then
    for f in kc_peak kc_freq; do
        [ "$(head -c 4 "$tmp/exp/$f.png" | od -An -c | tr -d ' ')" = '211PNG' ] && ok || bad "$f.png is not a PNG"
    done
fi

# a point that fails keeps the points before it in FILE.partial and leaves
# FILE alone: an undamped absorber (b on a, ab.c = 0) whose frequency
# sqrt(k / m) reaches the grid at point 2 (1 Hz), where b over a is
# unbounded, a clear error rather than a number
printf 'masses: [{name: a, m: 1}, {name: b, m: 1}]\nlinks:\n  - {name: g, between: [a, ground], k: 100, c: 1}\n  - {name: ab, between: [a, b], k: 1, c: 0}\nobservables: {ba: {num: b, den: a}}\n' >"$tmp/absorber.yaml"
echo "old" >"$tmp/u.csv"
expect "failing point" 1 "$WCFIT" sweep "$tmp/absorber.yaml" --observable ba --vary ab.k=1:39.47841760435743:3:log --fmin 0.5 --fmax 1.5 --df 0.25 -o "$tmp/u.csv"
grep -q 'sweep point 2: ba is unbounded at 1 Hz (an undamped resonance' "$tmp/err" && ok || bad "failing point message: $(cat "$tmp/err")"
[ "$(cat "$tmp/u.csv")" = old ] && ok || bad "a failing sweep changed its output file"
[ "$(nrows "$tmp/u.csv.partial")" -eq 2 ] && ok || bad "partial rows: $(cat "$tmp/u.csv.partial")"
# an undamped mode between the grid points: unbounded, by refined and by
# grid peaks alike (the grid maximum would be a finite wrong number)
und="$top_srcdir/tests/models/undamped.yaml"
for pk in refined grid; do
    expect "undamped between grid points ($pk)" 1 "$WCFIT" sweep "$und" --vary g.k=100:1000:3 --peak $pk
    grep -q 'sweep point 0: t is unbounded at 1.591549431 Hz (an undamped resonance' "$tmp/err" && ok || bad "undamped message ($pk): $(cat "$tmp/err")"
done
expect "bad --peak" 2 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:3 --peak top
grep -q -- "--peak: unknown peak 'top' (expected refined or grid)" "$tmp/err" && ok || bad "--peak message: $(cat "$tmp/err")"
expect "too many points" 2 "$WCFIT" sweep "$model" --vary cushion.k=1:2:5000 --vary cushion.c=1:2:5000
grep -q 'over the limit of 10000000 (raise it with --max-points' "$tmp/err" && ok || bad "limit message: $(cat "$tmp/err")"
expect "max-points lowered" 2 "$WCFIT" sweep "$model" --vary cushion.k=1:2:5 --max-points 4

# ride columns (--road or --psd): seat_percent and every mass's weighted
# r.m.s., each what wcfit seat gives at that point (one code path), in the
# identity, sharded and merged byte for byte, resumed, and read --from
rk="--vary cushion.k=5e4:5e5:4:log --vary cushion.c=200:4000:3:log --road C --speed 1.2"
# shellcheck disable=SC2086
expect "ride sweep" 0 "$WCFIT" sweep "$model" $rk -o "$tmp/ride.csv"
grep -q '^# ride: road C speed 1.2 wheelbase 0 weighting Wk seat seat frame frame duration 3600 s band 0.5:80 Hz; columns: seat_percent head_wrms_ms2 ' "$tmp/ride.csv" &&
    ok || bad "ride identity: $(grep '^# ride' "$tmp/ride.csv")"
hdr "$tmp/ride.csv" | grep -q ',f1_hz,seat_percent,head_wrms_ms2,.*,seat_wrms_ms2,frame_wrms_ms2,' && ok || bad "ride header: $(hdr "$tmp/ride.csv")"
row=$(awk -F, '$1 == 7' "$tmp/ride.csv")
k=$(echo "$row" | cut -d, -f2) c=$(echo "$row" | cut -d, -f3)
col() { hdr "$tmp/ride.csv" | tr ',' '\n' | grep -n "^$1\$" | cut -d: -f1; }
expect "seat at a ride point" 0 "$WCFIT" seat "$model" --road C --speed 1.2 --set cushion.k="$k" --set cushion.c="$c"
for q in seat_percent seat_wrms_ms2 head_wrms_ms2; do
    close "$(echo "$row" | cut -d, -f"$(col $q)")" "$(value "$tmp/out" $q)" 1e-10 && ok || bad "$q at point 7: sweep $(echo "$row" | cut -d, -f"$(col $q)"), seat $(value "$tmp/out" $q)"
done
# shellcheck disable=SC2086
expect "ride shard 0/2" 0 "$WCFIT" sweep "$model" $rk --shard 0/2 -o "$tmp/ride0.csv"
# shellcheck disable=SC2086
expect "ride shard 1/2" 0 "$WCFIT" sweep "$model" $rk --shard 1/2 -o "$tmp/ride1.csv"
expect "ride merge" 0 "$WCFIT" merge "$tmp/ride1.csv" "$tmp/ride0.csv" -o "$tmp/ride_m.csv"
cmp -s "$tmp/ride_m.csv" "$tmp/ride.csv" && ok || bad "merged ride shards differ from the whole"
# shellcheck disable=SC2086
expect "ride resume, complete" 0 "$WCFIT" sweep "$model" $rk --resume -o "$tmp/ride.csv"
expect "ride resume, another speed" 2 "$WCFIT" sweep "$model" --vary cushion.k=5e4:5e5:4:log --vary cushion.c=200:4000:3:log --road C --speed 2 --resume -o "$tmp/ride.csv"
grep -q '# ride: road C speed' "$tmp/err" && ok || bad "resume across rides: $(cat "$tmp/err")"
expect "plain merged with ride" 2 "$WCFIT" merge "$tmp/ride0.csv" "$tmp/shard1.csv"
"$WCFIT" sweep "$model" --vary cushion.k=5e4:5e5:4:log --vary cushion.c=200:4000:3:log --road C --speed 1.2 --lhs 40 -o "$tmp/ride_lhs.csv" ||
    bad "ride lhs"
expect "sensitivity --from a ride sweep" 2 "$WCFIT" sensitivity --from "$tmp/ride_lhs.csv" --quantity seat_wrms_ms2
expect "ride options without a ride" 2 "$WCFIT" sweep "$model" --vary cushion.k=1:2:2 --weighting Wd
grep -q 'are for ride or surface columns' "$tmp/err" && ok || bad "weighting alone: $(cat "$tmp/err")"
expect "transient options in a sweep" 2 "$WCFIT" sweep "$model" --vary cushion.k=1:2:2 --road C --speed 1 --input step:0.01
grep -q 'not sweep options' "$tmp/err" && ok || bad "--input in a sweep: $(cat "$tmp/err")"

# bad arguments
expect "no --vary" 2 "$WCFIT" sweep "$model"
grep -q 'give 1 to 64 --vary' "$tmp/err" && ok || bad "no --vary message"
expect "no N" 2 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6
expect "bad shard" 2 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:3 --shard 4/4
grep -q -- '--shard: expected I/N with 0 <= I < N' "$tmp/err" && ok || bad "shard message: $(cat "$tmp/err")"
expect "bad shard text" 2 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6:3 --shard x
expect "lhs and random" 2 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e6 --lhs 3 --random 3
expect "vary twice" 2 "$WCFIT" sweep "$model" --vary cushion.k=1:2:2 --vary cushion.k=1:3:2
expect "unknown observable" 2 "$WCFIT" sweep "$model" --vary cushion.k=1:2:2 --observable moon
# a table is the CSV's cells aligned; a table shard is refused (shards are CSV)
expect "table format" 0 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e5:2 --format table
grep -q '^point  *cushion.k' "$tmp/out" && ok || bad "sweep --format table: $(head -3 "$tmp/out")"
expect "table shard" 2 "$WCFIT" sweep "$model" --vary cushion.k=1e4:1e5:2 --format table --shard 0/2
expect "bad method" 2 "$WCFIT" sweep "$model" --vary cushion.k=1:2:2 --method modal

finish

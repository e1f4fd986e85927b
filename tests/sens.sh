#!/bin/sh
# sens.sh: wcfit sensitivity: Sobol indices of the cushion's k and c
# against a brute-force double-loop estimate from a grid sweep; the same
# indices computed in one process and read back from a sharded, merged
# sweep of the same design; Morris screening; ride quantities against
# wcfit seat; bad input.
set -u
. "${top_srcdir:?}/tests/lib.sh"
model="$top_srcdir/params/foam.yaml"
kc="--vary cushion.k=3e4:3e5:log --vary cushion.c=300:3000:log"

# Sobol first-order indices of the seat/frame peak frequency
# shellcheck disable=SC2086
expect "sobol" 0 "$WCFIT" sensitivity "$model" $kc --samples 4096 --quantity seat_transmissibility_freq_hz --format csv
cp "$tmp/out" "$tmp/sobol.csv"
[ "$(head -n 1 "$tmp/out")" = "quantity,parameter,S1,S1_lo,S1_hi,ST,ST_lo,ST_hi" ] && ok || bad "sobol header: $(head -n 1 "$tmp/out")"
# brute force: V_k = Var_k(E_c[f | k]) over a 64 x 64 grid uniform in log k
# and log c (bin midpoints), and the same for c; S = V_i / Var f
"$WCFIT" sweep "$model" --vary cushion.k=$(awk 'BEGIN { printf "%.12g", 3e4 * 10 ^ (0.5 / 64) }'):$(awk 'BEGIN { printf "%.12g", 3e5 * 10 ^ (-0.5 / 64) }'):64:log \
    --vary cushion.c=$(awk 'BEGIN { printf "%.12g", 300 * 10 ^ (0.5 / 64) }'):$(awk 'BEGIN { printf "%.12g", 3000 * 10 ^ (-0.5 / 64) }'):64:log \
    --quiet -o "$tmp/grid.csv"
grep -v '^#' "$tmp/grid.csv" | awk -F, 'NR > 1 { f = $5; i = int($1 / 64); j = $1 % 64
        sk[i] += f; sc[j] += f; s += f; s2 += f * f; n++ }
    END { m = s / n; v = s2 / n - m * m
          for (i = 0; i < 64; i++) { a = sk[i] / 64 - m; vk += a * a / 64; b = sc[i] / 64 - m; vc += b * b / 64 }
          printf "%.6f %.6f\n", vk / v, vc / v }' >"$tmp/brute"
read -r bk bc <"$tmp/brute"
for p in cushion.k cushion.c; do
    want=$bk
    [ $p = cushion.c ] && want=$bc
    awk -F, -v p=$p -v w="$want" '$2 == p { d = $3 - w; if (d < 0) d = -d; h = ($5 - $4) / 2
            exit !(d <= h + 0.01) }' "$tmp/sobol.csv" && ok ||
        bad "$p: Sobol S1 $(awk -F, -v p=$p '$2 == p { print $3 " [" $4 ", " $5 "]" }' "$tmp/sobol.csv"), brute force $want"
done
awk -F, '{ s += $3 } END { exit !(s > 0.8 && s <= 1.05) }' "$tmp/sobol.csv" && ok || bad "first-order indices do not nearly sum to 1 (k and c hardly interact)"

# the same study as a sweep in 3 shards, merged, read back
i=0
while [ $i -lt 3 ]; do
    # shellcheck disable=SC2086
    "$WCFIT" sweep "$model" $kc --sobol 4096 --shard $i/3 --quiet -o "$tmp/s$i.csv" || bad "shard $i"
    i=$((i + 1))
done
"$WCFIT" merge "$tmp/s0.csv" "$tmp/s1.csv" "$tmp/s2.csv" -o "$tmp/merged.csv" || bad "merge"
# sensitivity --shard writes the same shard as sweep --sobol --shard
# shellcheck disable=SC2086
expect "sensitivity --shard" 0 "$WCFIT" sensitivity "$model" $kc --samples 4096 --shard 1/3 -o "$tmp/t1.csv"
cmp -s "$tmp/t1.csv" "$tmp/s1.csv" && ok || bad "sensitivity --shard 1/3 differs from sweep --sobol --shard 1/3"
expect "sensitivity --from" 0 "$WCFIT" sensitivity --from "$tmp/merged.csv" --quantity seat_transmissibility_freq_hz --format csv
# the file keeps 12 digits: the indices agree to about that
same_rows "$tmp/out" "$tmp/sobol.csv" 1e-8 && ok || bad "--from differs from the in-process study"
expect "--from a shard" 2 "$WCFIT" sensitivity --from "$tmp/s1.csv"
grep -q 'one shard of the sweep; merge the shards first' "$tmp/err" && ok || bad "--from a shard: $(cat "$tmp/err")"
"$WCFIT" sweep "$model" --vary cushion.k=3e4:3e5:5 --quiet -o "$tmp/g5.csv"
expect "--from a grid sweep" 2 "$WCFIT" sensitivity --from "$tmp/g5.csv"
grep -q 'not a sweep of a sensitivity design' "$tmp/err" && ok || bad "--from a grid: $(cat "$tmp/err")"
# a reader of wcfit's files checks the header against the identity: two
# axis columns swapped would give one axis's indices to the other
awk -F, 'BEGIN { OFS = "," } /^#/ { print; next } { t = $2; $2 = $3; $3 = t; print }' \
    "$tmp/merged.csv" >"$tmp/swapped.csv"
expect "--from swapped columns" 2 "$WCFIT" sensitivity --from "$tmp/swapped.csv"
grep -q "^wcfit: $tmp/swapped.csv:13: the header does not match the '# axes:' and '# series:' lines" "$tmp/err" &&
    ok || bad "--from swapped: $(cat "$tmp/err")"
# CRLF (an editor's save) reads as the same file
sed 's/$/\r/' "$tmp/merged.csv" >"$tmp/crlf.csv"
expect "--from CRLF" 0 "$WCFIT" sensitivity --from "$tmp/crlf.csv" --quantity seat_transmissibility_freq_hz --format csv
same_rows "$tmp/out" "$tmp/sobol.csv" 1e-8 && ok || bad "--from a CRLF file differs"
# options that would change FILE's numbers are refused, not ignored
for o in "--set cushion.c=900" "--seed 5" "--fmax 20" "--observable seat" "--peak grid"; do
    # shellcheck disable=SC2086
    expect "--from $o" 2 "$WCFIT" sensitivity --from "$tmp/merged.csv" $o
    grep -q "^wcfit: --from FILE: " "$tmp/err" && ok || bad "--from $o: $(cat "$tmp/err")"
done

# Morris: mu* ranks k above c for the peak frequency; the table form
# shellcheck disable=SC2086
expect "morris" 0 "$WCFIT" sensitivity "$model" $kc --method morris --samples 40 --quantity seat_transmissibility_freq_hz --format csv
awk -F, '$2 == "cushion.k" { k = $4 } $2 == "cushion.c" { c = $4 } END { exit !(k > 2 * c && c > 0) }' "$tmp/out" && ok || bad "Morris mu*: $(cat "$tmp/out")"
# shellcheck disable=SC2086
expect "sobol table" 0 "$WCFIT" sensitivity "$model" $kc --samples 64 --threads 2
grep -q '^wcfit sensitivity: Sobol indices, Saltelli design of 64 base samples (256 runs, seed 1)' "$tmp/out" && ok || bad "table heading"

# ride quantities: the runs' values are wcfit seat's.  With one axis a
# Morris trajectory is the pair (0, 2/3) or (1/3, 1) of its range, so mu
# lies between those two elementary effects, computed here by wcfit seat
expect "morris, ride" 0 "$WCFIT" sensitivity "$model" --vary cushion.k=1e5:2e5 --method morris --samples 4 --road C --speed 1.5 --quantity head_wrms_ms2 --format csv
mu=$(awk -F, '$2 == "cushion.k" { print $3 }' "$tmp/out")
for u in 0 1 2 3; do
    k=$(awk -v u=$u 'BEGIN { printf "%.17g", 1e5 + (u / 3) * 1e5 }')
    "$WCFIT" seat "$model" --set cushion.k=$k --road C --speed 1.5 | awk -F, '$1 == "head_wrms_ms2" { print $2 }' >"$tmp/seat$u"
done
awk -v mu="$mu" -v a="$(cat "$tmp/seat0")" -v b="$(cat "$tmp/seat1")" -v c="$(cat "$tmp/seat2")" -v d="$(cat "$tmp/seat3")" \
    'BEGIN { e1 = (c - a) / (2 / 3); e2 = (d - b) / (2 / 3); lo = e1 < e2 ? e1 : e2; hi = e1 < e2 ? e2 : e1
             t = 1e-6 * (hi < 0 ? -hi : hi); exit !(mu >= lo - t && mu <= hi + t && mu != "") }' &&
    ok || bad "Morris mu $mu of head_wrms_ms2 is not between the seat runs' effects"
# shellcheck disable=SC2086
expect "sobol, ride" 0 "$WCFIT" sensitivity "$model" $kc --samples 64 --road C --speed 1.5 --format csv
[ "$(cut -d, -f1 "$tmp/out" | sort -u | tr '\n' ' ')" = "f1_hz quantity seat_percent seat_transmissibility_freq_hz seat_transmissibility_peak seat_wrms_ms2 " ] && ok || bad "ride defaults: $(cut -d, -f1 "$tmp/out" | sort -u | tr '\n' ' ')"
# shellcheck disable=SC2086
expect "ride without a road" 2 "$WCFIT" sensitivity "$model" $kc --quantity seat_percent
grep -q 'ride quantities need --road and --speed, or --psd' "$tmp/err" && ok || bad "ride hint: $(cat "$tmp/err")"
# shellcheck disable=SC2086
expect "road without speed" 2 "$WCFIT" sensitivity "$model" $kc --road C
grep -q '^wcfit: sensitivity: --road needs --speed V' "$tmp/err" && ok || bad "road speed: $(cat "$tmp/err")"

# bad input: exit 2, saying why
# shellcheck disable=SC2086
expect "too few samples" 2 "$WCFIT" sensitivity "$model" $kc --samples 8
grep -q '^wcfit: --samples: Sobol indices need at least 16 base samples, got 8' "$tmp/err" && ok || bad "few samples: $(cat "$tmp/err")"
# shellcheck disable=SC2086
expect "unknown quantity" 2 "$WCFIT" sensitivity "$model" $kc --quantity seat_percent
grep -q "^wcfit: --quantity: unknown quantity 'seat_percent' (this study has seat_transmissibility_peak, " "$tmp/err" && ok || bad "unknown quantity: $(cat "$tmp/err")"
# shellcheck disable=SC2086
expect "not a sensitivity option" 2 "$WCFIT" sensitivity "$model" $kc --input step:0.01
expect "unknown method" 2 "$WCFIT" sensitivity "$model" --vary cushion.k=1:2 --method fast
grep -q "^wcfit: --method: unknown method 'fast' (expected sobol or morris)" "$tmp/err" && ok || bad "method: $(cat "$tmp/err")"
expect "no axes" 2 "$WCFIT" sensitivity "$model"
expect "--from with a model" 2 "$WCFIT" sensitivity "$model" --from "$tmp/merged.csv"
# an output that does not vary has no index: f1 over damping alone
expect "constant quantity" 2 "$WCFIT" sensitivity "$model" --vary cushion.c=300:3000 --samples 16 --quantity f1_hz
grep -q '^wcfit: f1_hz: the output does not vary over the design' "$tmp/err" && ok || bad "constant: $(cat "$tmp/err")"
# ... but among the default quantities it is said and skipped: a damping
# study runs (it failed on f1_hz, which damping does not move)
expect "damping only" 0 "$WCFIT" sensitivity "$model" --vary cushion.c=300:3000 --vary pelvis_seat.c=100:800 --samples 16
grep -q '^f1_hz: constant over the design (variance .*): no indices$' "$tmp/out" && grep -q '^seat_transmissibility_peak' "$tmp/out" &&
    ok || bad "damping only: $(cat "$tmp/out")"
expect "damping only, csv" 0 "$WCFIT" sensitivity "$model" --vary cushion.c=300:3000 --vary pelvis_seat.c=100:800 --samples 16 --format csv
grep -q '^wcfit: warning: f1_hz is constant over the design' "$tmp/err" && ! grep -q '^f1_hz,' "$tmp/out" &&
    grep -q '^seat_transmissibility_peak,cushion.c,' "$tmp/out" && ok || bad "damping only, csv: $(cat "$tmp/err")"
# bootstrap intervals: enough resamplings, and one to a side of its
# estimate said (seed 22 at 16 samples and 10 resamplings has one)
expect "--boot 1" 2 "$WCFIT" sensitivity "$model" --vary cushion.k=1e4:1e6 --vary cushion.c=100:1000 --samples 16 --boot 1
grep -q '^wcfit: --boot: a bootstrap needs at least 10 resamplings, got 1' "$tmp/err" && ok || bad "--boot 1: $(cat "$tmp/err")"
expect "biased interval" 0 "$WCFIT" sensitivity "$model" --vary cushion.k=1e4:1e6 --vary cushion.c=100:1000 --samples 16 --boot 10 --seed 22 --format csv
awk -F, '$1 == "seat_transmissibility_peak" && $2 == "cushion.c" && ($3 < $4 || $3 > $5 || $6 < $7 || $6 > $8) { n++ } END { exit n != 1 }' "$tmp/out" &&
    grep -q '^wcfit: warning: seat_transmissibility_peak, cushion.c: a bootstrap interval does not contain its estimate' "$tmp/err" &&
    ok || bad "biased interval not said: $(cat "$tmp/err")"
# a Sobol study with 400 or more resamplings says it is one (a dangling
# else printed a Morris header under it)
expect "Sobol, --boot 400" 0 "$WCFIT" sensitivity "$model" --vary cushion.k=1e4:1e6 --vary cushion.c=100:1000 --samples 16 --boot 400
grep -q '^wcfit sensitivity: Sobol indices' "$tmp/out" && ! grep -q 'Morris' "$tmp/out" && ok || bad "Sobol header: $(head -n 3 "$tmp/out")"
finish

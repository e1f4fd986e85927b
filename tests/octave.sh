#!/bin/sh
# octave.sh: experiments/weerapong2023/recomputed.csv is reproduced by an
# independent GNU Octave script (experiments/weerapong2023/recompute.m,
# which neither reads wcfit's files nor calls it), each peak and frequency
# within the file's tolerance.  Skipped (77) without octave-cli, unless
# WCFIT_REQUIRE_OCTAVE=1 (CI installs it).
set -u
. "${top_srcdir:?}/tests/lib.sh"
need octave-cli "${WCFIT_REQUIRE_OCTAVE:-0}" command -v octave-cli
dir="$top_srcdir/experiments/weerapong2023"
expect "octave recompute" 0 octave-cli --no-gui --norc --quiet "$dir/recompute.m"
grep -v '^#' "$dir/recomputed.csv" | awk -F, 'NR > 1' >"$tmp/want"
awk -F, 'NR > 1' "$tmp/out" >"$tmp/got"
[ "$(wc -l <"$tmp/got")" -eq "$(wc -l <"$tmp/want")" ] && ok || bad "octave printed $(wc -l <"$tmp/got") series, recomputed.csv has $(wc -l <"$tmp/want")"
while IFS=, read -r series peak ptol freq ftol where; do
    line=$(awk -F, -v s="$series" '$1 == s' "$tmp/got")
    gp=$(echo "$line" | cut -d, -f2) gf=$(echo "$line" | cut -d, -f3)
    near "$gp" "$peak" "$ptol" && near "$gf" "$freq" "$ftol" && ok ||
        bad "$series: octave $gp at $gf Hz, recomputed.csv $peak at $freq Hz ($where)"
done <"$tmp/want"
finish

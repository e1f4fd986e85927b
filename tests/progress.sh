#!/bin/sh
# progress.sh: progress on stderr, as a user sees it: under a pseudo-terminal
# (script -qc) transient, design, sweep, fit --ci bootstrap and respond draw a
# "WHAT: NN %" line, --quiet silences it, and none of it reaches an output
# file; with stderr not a terminal nothing is drawn unless --progress; a
# command stopped by SIGINT says where it was and leaves no output behind.
set -u
. "${top_srcdir:?}/tests/lib.sh"
need script 0 sh -c 'command -v script'
model="$top_srcdir/params/foam.yaml"
"$WCFIT" road --road C --speed 1 --duration 60 --dt 0.001 -o "$tmp/road.csv" || bad "road"
tty() { # NAME FILE CMD...: CMD under a pseudo-terminal, its terminal output in FILE
    name=$1 file=$2; shift 2
    script -qec "$*" /dev/null >"$file" 2>&1 || bad "$name: exit $? under script: $(tail -c 300 "$file")"
}
tty "transient" "$tmp/t1" "'$WCFIT' transient '$model' --input file:$tmp/road.csv --duration 60 --dt 0.001 -o '$tmp/tr.csv'"
grep -q 'transient: *[0-9]* % ([0-9]* of 60001)' "$tmp/t1" && ok || bad "transient draws no progress: $(tail -c 200 "$tmp/t1")"
grep -q 'transient:' "$tmp/tr.csv" && bad "progress in the output file" || ok
[ "$(head -n 1 "$tmp/tr.csv" | cut -c1-18)" = "time_s,head_disp_m" ] && ok || bad "transient output: $(head -c 80 "$tmp/tr.csv")"
tty "transient --quiet" "$tmp/t2" "'$WCFIT' transient '$model' --input file:$tmp/road.csv --duration 60 --dt 0.001 --quiet -o '$tmp/tr2.csv'"
grep -q 'transient:' "$tmp/t2" && bad "--quiet still draws: $(cat "$tmp/t2")" || ok
cmp -s "$tmp/tr.csv" "$tmp/tr2.csv" && ok || bad "--quiet changed the output"
# not a terminal: nothing, unless --progress
"$WCFIT" transient "$model" --input "file:$tmp/road.csv" --duration 10 -o "$tmp/tr3.csv" 2>"$tmp/err" || bad "transient to a file"
[ ! -s "$tmp/err" ] && ok || bad "progress drawn into a file: $(cat "$tmp/err")"
"$WCFIT" transient "$model" --input "file:$tmp/road.csv" --duration 10 --progress -o "$tmp/tr3.csv" 2>"$tmp/err" || bad "transient --progress"
grep -q 'transient: *[0-9]* %' "$tmp/err" && ok || bad "--progress draws nothing: $(cat "$tmp/err")"
# the long commands
tty "design" "$tmp/t3" "'$WCFIT' design '$model' --param cushion.k=5e4:5e5:log --param cushion.c=100:5000:log --minimize seat_transmissibility_peak --starts 2 -o '$tmp/design.txt'"
grep -q 'design: *[0-9]* %' "$tmp/t3" && ok || bad "design draws no progress: $(tail -c 200 "$tmp/t3")"
grep -q 'design:  *[0-9]* %' "$tmp/design.txt" && bad "progress in design's report" || ok
tty "sweep" "$tmp/t4" "'$WCFIT' sweep '$model' --vary cushion.k=1e4:1e6:30:log --vary cushion.c=1e2:1e4:30:log -o '$tmp/sweep.csv'"
grep -q 'sweep: *[0-9]* % ([0-9]* of 900)' "$tmp/t4" && ok || bad "sweep draws no progress: $(tail -c 200 "$tmp/t4")"
"$WCFIT" frf "$model" --set cushion.k=6e4 --set cushion.c=900 --points 25 --log |
    awk -F, 'BEGIN { srand(4); print "freq_hz,transmissibility,sd" }
             NR > 1 { printf "%s,%.8f,0.02\n", $1, $24 + 0.02 * (rand() - 0.5) }' >"$tmp/noisy.csv"
tty "fit bootstrap" "$tmp/t5" "'$WCFIT' fit '$model' '$tmp/noisy.csv' --ci bootstrap --boot 100 -o '$tmp/fit.txt'"
grep -q 'fit: bootstrap replicates: *[0-9]* % ([0-9]* of 100)' "$tmp/t5" && ok || bad "bootstrap draws no progress: $(tail -c 200 "$tmp/t5")"
"$WCFIT" road --road C --speed 1 --duration 600 --dt 0.001 --acceleration -o "$tmp/racc.csv" || bad "road --acceleration"
tty "respond" "$tmp/t6" "'$WCFIT' respond '$model' --input '$tmp/racc.csv:acceleration_ms2' --select seat -o '$tmp/resp.csv'"
grep -q 'respond: frequencies: *[0-9]* % ([0-9]* of [0-9]*)' "$tmp/t6" && ok || bad "respond draws no progress: $(tail -c 200 "$tmp/t6")"
grep -q 'respond:' "$tmp/resp.csv" && bad "progress in respond's recording" || ok
# interrupted: where it was, and no output
"$WCFIT" road --road C --speed 1 --duration 600 --dt 0.001 -o "$tmp/long.csv" || bad "long road"
timeout -s INT 2 "$WCFIT" transient "$model" --input "file:$tmp/long.csv" --duration 600 --dt 0.001 -o "$tmp/cut.csv" 2>"$tmp/err"
st=$?
[ "$st" -ne 0 ] && ok || bad "transient was not interrupted (exit 0): make the run longer"
grep -q '^wcfit: interrupted: transient: *[0-9]* % ([0-9]* of 600001)' "$tmp/err" && ok || bad "where it was: $(cat "$tmp/err")"
ls "$tmp"/cut.csv* >/dev/null 2>&1 && bad "an interrupted output left $(ls "$tmp"/cut.csv*)" || ok
finish

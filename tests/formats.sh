#!/bin/sh
# formats.sh: every command writes table, CSV and JSON (--format), by its own
# writer or by converting its CSV (src/cli/convert.c): the JSON is valid,
# one object per block on its own line, with the CSV's every cell (numbers
# as numbers, to the CSV's digits); the table holds the CSV's cells; the
# defaults follow the one rule (a table for a report, CSV for data); -o
# FILE gets the converted output atomically, a failed command none; what
# must stay CSV (sweep shards and resumes, estimate's several files) says so.
set -u
. "${top_srcdir:?}/tests/lib.sh"
M="$top_srcdir/params/foam.yaml"
py=/usr/bin/python3
"$WCFIT" road --road C --speed 1 --duration 4 --dt 0.001 --acceleration --seed 3 -o "$tmp/in_road.csv"
"$WCFIT" respond "$M" --input "$tmp/in_road.csv:acceleration_ms2" --periodic --select frame,seat -o "$tmp/in_rec.csv"
# name|arguments|default format
cat >"$tmp/cmds" <<EOF2
fit|$M $top_srcdir/data/garcia_mendez.csv --no-screen|table
modes|$M|table
frf|$M --points 5|csv
peaks|$M|table
sweep|$M --vary cushion.k=1e4:1e5:3|csv
weighting|Wk --freq 1,2,4|csv
seat|$M --road C --speed 1|csv
transient|$M --input step:0.01 --duration 0.02 --dt 0.01|csv
compare|$M $M --observable head|table
sensitivity|$M --vary cushion.k=5e4:5e5 --vary cushion.c=500:3000 --method morris --samples 4|table
design|$M --param cushion.k=5e4:5e5:log --minimize seat_peak --starts 2|table
estimate|$tmp/in_rec.csv --input frame --response seat --segment 2|csv
evaluate|$tmp/in_rec.csv --channel seat|table
road|--road C --speed 1 --duration 0.2 --dt 0.005|csv
respond|$M --input $tmp/in_road.csv:acceleration_ms2 --periodic --select seat|csv
merge|$tmp/shard.csv|csv
EOF2
"$WCFIT" sweep "$M" --vary cushion.k=1e4:1e5:3 -o "$tmp/shard.csv"
have_py=0
"$py" -c 'import json' 2>/dev/null && have_py=1
while IFS='|' read -r cmd args dflt; do
    # shellcheck disable=SC2086
    "$WCFIT" $cmd $args --format csv >"$tmp/$cmd.csv" 2>"$tmp/err" || bad "$cmd --format csv: $(cat "$tmp/err")"
    # shellcheck disable=SC2086
    "$WCFIT" $cmd $args --format json >"$tmp/$cmd.json" 2>"$tmp/err" || bad "$cmd --format json: $(cat "$tmp/err")"
    # shellcheck disable=SC2086
    "$WCFIT" $cmd $args --format table >"$tmp/$cmd.table" 2>"$tmp/err" || bad "$cmd --format table: $(cat "$tmp/err")"
    # shellcheck disable=SC2086
    "$WCFIT" $cmd $args >"$tmp/$cmd.default" 2>/dev/null
    [ -s "$tmp/$cmd.json" ] && [ -s "$tmp/$cmd.table" ] && ok || bad "$cmd: an empty json or table"
    if [ "$dflt" = csv ]; then cmp -s "$tmp/$cmd.default" "$tmp/$cmd.csv"; else cmp -s "$tmp/$cmd.default" "$tmp/$cmd.table"; fi &&
        ok || bad "$cmd: the default is not its $dflt"
    [ "$have_py" = 1 ] || continue
    "$py" - "$tmp/$cmd.csv" "$tmp/$cmd.json" "$cmd" >"$tmp/py" 2>&1 <<'PY'
import csv, json, math, sys
csvf, jsf, cmd = sys.argv[1:]
objs = [json.loads(l) for l in open(jsf) if l.strip()] if cmd != "fit" else []
if cmd == "fit":     # its own JSON: one document
    sys.exit(0 if json.load(open(jsf)) else 1)
# the CSV's blocks: header and rows after the comment lines
blocks, cur = [], None
for line in open(csvf).read().split("\n"):
    if not line.strip() or line.startswith("#"):
        if cur and cur["rows"] is not None: blocks.append(cur); cur = None
        continue
    if cur is None: cur = {"head": next(csv.reader([line])), "rows": []}
    else: cur["rows"].append(next(csv.reader([line])))
if cur: blocks.append(cur)
assert len(objs) == len(blocks), (len(objs), len(blocks))
def same(cell, v):
    if cell == "": return v is None
    try: x = float(cell)
    except ValueError: return v == cell
    if not math.isfinite(x): return v == cell
    return isinstance(v, (int, float)) and not isinstance(v, bool) and (v == x)
for o, b in zip(objs, blocks):
    h = b["head"]
    if h[:2] == ["quantity", "value"]:
        for r in b["rows"]:
            assert same(r[1], o["values"][r[0]]), (r, o["values"].get(r[0]))
        continue
    assert o["columns"] == h, (o["columns"], h)
    assert len(o["rows"]) == len(b["rows"])
    for r, jr in zip(b["rows"], o["rows"]):
        for name, cell in zip(h, r):
            assert same(cell, jr[name]), (name, cell, jr[name])
PY
    if [ $? -eq 0 ]; then ok; else bad "$cmd: the JSON is not the CSV: $(tail -3 "$tmp/py")"; fi
done <"$tmp/cmds"
[ "$have_py" = 1 ] || echo "SKIP: python3 not found: the JSON is not parsed"
# the table of a converted command holds the CSV's cells (%.6g)
awk 'NR == 2 { print $1, $2 }' "$tmp/transient.table" | grep -q '^0 0$' && ok || bad "transient's table: $(head -2 "$tmp/transient.table")"
grep -q '^# source: wcfit road' "$tmp/road.table" && ok || bad "road's table keeps the comments: $(head -2 "$tmp/road.table")"
# -o FILE: the converted output, atomically; a failure writes nothing
expect "json to a file" 0 "$WCFIT" frf "$M" --points 5 --format json -o "$tmp/o.json"
cmp -s "$tmp/o.json" "$tmp/frf.json" && [ ! -s "$tmp/out" ] && ok || bad "frf -o json: $(head -c 200 "$tmp/o.json")"
expect "a failing command" 2 "$WCFIT" frf "$M" --points 5 --set nosuch.k=1 --format json -o "$tmp/none.json"
[ ! -e "$tmp/none.json" ] && ok || bad "a failed json run wrote its output"
cp "$top_srcdir/tests/models/occupant_rigid_seat.yaml" "$tmp/copy.yaml"
expect "the model as the output" 2 "$WCFIT" frf "$tmp/copy.yaml" --points 3 --format json -o "$tmp/copy.yaml"
cmp -s "$tmp/copy.yaml" "$top_srcdir/tests/models/occupant_rigid_seat.yaml" && grep -q "copy.yaml: is also the output .*copy.yaml" "$tmp/err" &&
    ok || bad "the model as a json output: $(cat "$tmp/err")"
# a converted output's directory is found before the work
expect "a converted output in no directory" 2 "$WCFIT" sweep "$top_srcdir/params/foam.yaml" --vary cushion.k=1e4:1e6:400:log --vary cushion.c=1e2:1e4:400:log --format json -o "$tmp/no/such/s.json"
grep -q "no/such/s.json: cannot create output" "$tmp/err" && ok || bad "converted -o: $(cat "$tmp/err")"
# a design that misses its constraints (exit 1) keeps its closest point in
# JSON as in CSV
expect "design json, unmet" 1 "$WCFIT" design "$top_srcdir/params/foam.yaml" --param cushion.k=5e4:5e5:log --param cushion.c=100:5000:log --minimize seat_transmissibility_peak --constraint "cushion_deflection_mm<=1" --starts 1 --format json -o "$tmp/d.json"
[ -s "$tmp/d.json" ] && "$py" -c "import json; [json.loads(l) for l in open('$tmp/d.json') if l.strip()]" && ok || bad "design json unmet: $(head -c 200 "$tmp/d.json"; cat "$tmp/err")"
grep -q "no parameters within the bounds meet the constraints" "$tmp/err" && grep -q '"cushion.k"' "$tmp/d.json" && ok || bad "design json unmet: $(cat "$tmp/err")"
# what stays CSV
expect "sweep --resume json" 2 "$WCFIT" sweep "$M" --vary cushion.k=1e4:1e5:3 --resume -o "$tmp/r.json" --format json
grep -q "shards, resumable sweeps and identities are CSV" "$tmp/err" && ok || bad "sweep --resume json: $(cat "$tmp/err")"
expect "estimate, two responses, json" 2 "$WCFIT" estimate "$tmp/in_rec.csv" --input frame --response seat,frame -o "$tmp/e{}.json" --format json
grep -q "several --response channels write one CSV data file each" "$tmp/err" && ok || bad "estimate json: $(cat "$tmp/err")"
expect "an unknown format" 2 "$WCFIT" frf "$M" --format yaml
grep -q "unknown format 'yaml' (expected table, csv or json)" "$tmp/err" && ok || bad "unknown format: $(cat "$tmp/err")"
finish

# tests/lib.sh: shared by the shell tests (sourced).  Sets tmp (removed at
# exit), counts checks in n and failures in fail.
#   ok / bad MESSAGE      count a passed / failed check
#   expect NAME STATUS COMMAND...   run COMMAND (stdout in $tmp/out, stderr
#                         in $tmp/err), check its exit status
#   value FILE KEY        the second CSV field of the row whose first is KEY
#   near A B TOL          |A - B| <= TOL;  close A B REL: |A - B| <= REL |B|
#   hdr FILE / nrows FILE the CSV header / the number of rows of a file
#                         with '#' comment lines (a sweep file)
#   finish                print "N passed, N failed" and exit accordingly
#   need WHAT REQUIRED COMMAND...   an independent reference: unless
#                         COMMAND succeeds, "SKIP: WHAT not found" and exit
#                         77, or with REQUIRED = 1 (CI) "FAIL: ..." and exit 1
: "${WCFIT:?set WCFIT to the wcfit binary}" "${top_srcdir:?}"
fail=0 n=0
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
ok() { n=$((n + 1)); }
bad() { n=$((n + 1)); fail=$((fail + 1)); echo "FAIL: $*"; }
expect() {
    name=$1 want=$2
    shift 2
    "$@" >"$tmp/out" 2>"$tmp/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then ok; else bad "$name: exit $rc, want $want: $(head -n 3 "$tmp/err")"; fi
}
value() { awk -F, -v q="$2" '$1 == q { print $2 }' "$1"; }
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d <= t) }'; }
close() { awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; exit !(a != "" && d <= r * m) }'; }
hdr() { grep -v '^#' "$1" | head -n 1; }
# same_rows A B REL: two CSV files of the same shape (after their '#'
# lines) with equal text fields and numbers within REL relative (phases:
# columns named *phase_deg*, within REL * 1e3 degrees, modulo 360)
same_rows() {
    awk -F, -v r="$3" '
        FNR == 1 { f++ }
        /^#/ { next }
        f == 1 { a[++na] = $0; next }
        { nb++; if (nb > na) { bad = 1; exit }
          nf = split(a[nb], x, ","); if (nf != NF) { bad = 1; exit }
          if (nb == 1) { for (i = 1; i <= NF; i++) ph[i] = ($i ~ /phase_deg/); if (a[nb] != $0) bad = 1; next }
          for (i = 1; i <= NF; i++) {
              if (x[i] == $i) continue
              if (x[i] !~ /^[-+0-9.eE]+$/ || $i !~ /^[-+0-9.eE]+$/) { bad = 1; exit }
              d = x[i] - $i; if (d < 0) d = -d
              if (ph[i]) { if (d > 180) d = 360 - d; if (d > r * 1e3) bad = 1 }
              else { m = $i < 0 ? -$i : $i; if (d > r * m) bad = 1 }
          } }
        END { exit !(bad == 0 && nb == na) }' "$1" "$2"
}
nrows() { grep -v '^#' "$1" | awk 'NR > 1' | wc -l; }
finish() {
    echo "$((n - fail)) passed, $fail failed"
    [ "$fail" -eq 0 ]
    exit $?
}
need() {
    what=$1 required=$2
    shift 2
    "$@" >/dev/null 2>&1 && return 0
    [ "$required" = 1 ] && { echo "FAIL: $what not found"; exit 1; }
    echo "SKIP: $what not found"
    exit 77
}

# experiments/common.sh: sourced by the experiment scripts.
# Sets top (source tree), wcfit (binary: $WCFIT, else src/wcfit, else
# wcfit on PATH), out (output folder: $1, else ./out-NAME) and plot=1 when
# gnuplot is there.
top=$(cd "$(dirname "$0")/.." && pwd)
wcfit=${WCFIT:-$top/src/wcfit}
[ -x "$wcfit" ] || wcfit=$(command -v wcfit || true)
[ -n "$wcfit" ] || { echo "$0: no wcfit binary (build it, or set WCFIT)" >&2; exit 2; }
out=${1:-out-$(basename "$0" .sh)}
mkdir -p "$out"
plot=0
command -v gnuplot >/dev/null 2>&1 && plot=1

# scans CSV DAT: the sweep CSV as gnuplot grid data: identity comments and
# header dropped, a blank line whenever the first varied column (the
# slowest axis) changes.
scans() {
    awk -F, '/^#/ { next } !h { h = 1; next } { if (n++ && $2 != prev) print ""; prev = $2; print }' "$1" >"$2"
}

# rows CSV DAT: the sweep CSV's rows only (identity comments and header
# dropped), for gnuplot.
rows() {
    awk '/^#/ { next } !h { h = 1; next } { print }' "$1" >"$2"
}

#!/bin/sh
# tests/installcheck.sh: `make installcheck`: builds the program of
# doc/library.md against the installed library with pkg-config, runs it on
# the shipped model and data, and compares its numbers with the installed
# wcfit's.  Environment: top_srcdir, PREFIX (the install prefix, with any
# DESTDIR), LIBDIR, BINDIR, CC.
set -eu
: "${top_srcdir:?}" "${PREFIX:?}" "${LIBDIR:?}" "${BINDIR:?}"
cc=${CC:-cc}
t=$(mktemp -d) || exit 1
trap 'rm -rf "$t"' EXIT
awk '/^```c$/ { f = 1; next } /^```$/ { f = 0 } f' "$top_srcdir/doc/library.md" >"$t/example.c"
[ -s "$t/example.c" ] || { echo "installcheck: no C program in doc/library.md" >&2; exit 1; }
PKG_CONFIG_PATH="$LIBDIR/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
export PKG_CONFIG_PATH
flags=$(pkg-config --define-variable=prefix="$PREFIX" --cflags --libs wcfit)
# shellcheck disable=SC2086
$cc -std=c11 -Wall -Wextra -Werror -o "$t/example" "$t/example.c" $flags
model="$top_srcdir/params/foam.yaml" data="$top_srcdir/data/garcia_mendez.csv"
LD_LIBRARY_PATH="$LIBDIR${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$t/example" "$model" "$data" >"$t/out"
cat "$t/out"
fail=0
"$BINDIR/wcfit" peaks "$model" --set cushion.k=1.2e5 --format csv >"$t/peaks.csv"
"$BINDIR/wcfit" fit "$model" "$data" --set cushion.k=1.2e5 --format csv --no-screen >"$t/fit.csv"
want_peak=$(awk -F, '$1 == "torso" { print $2, $3 }' "$t/peaks.csv")
got_peak=$(awk '$1 == "torso" { print $3, $5 }' "$t/out")
want_k=$(awk -F, '$1 == "cushion.k" { print $2 }' "$t/fit.csv")
got_k=$(awk '$1 == "cushion.k" { print $2 }' "$t/out")
awk -v a="$got_peak" -v b="$want_peak" 'BEGIN { split(a, x, " "); split(b, y, " ");
    for (i = 1; i <= 2; i++) { d = x[i] - y[i]; if (d < 0) d = -d; if (!(y[i] > 0) || d > 1e-9 * y[i]) exit 1 } }' ||
    { echo "installcheck: torso peak $got_peak, wcfit peaks says $want_peak" >&2; fail=1; }
awk -v a="$got_k" -v b="$want_k" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(b > 0 && d <= 1e-5 * b) }' ||
    { echo "installcheck: fitted cushion.k $got_k, wcfit fit says $want_k" >&2; fail=1; }
[ "$fail" -eq 0 ] && echo "installcheck: the library example agrees with wcfit"
exit "$fail"

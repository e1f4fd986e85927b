#!/bin/sh
# reference.sh: doc/reference.md is what scripts/reference makes of the
# public headers (regenerate it with scripts/reference doc/reference.md),
# and names every function the library exports.
set -u
. "${top_srcdir:?}/tests/lib.sh"
sh "$top_srcdir/scripts/reference" >"$tmp/ref.md" 2>"$tmp/err" || bad "scripts/reference: $(cat "$tmp/err")"
if cmp -s "$tmp/ref.md" "$top_srcdir/doc/reference.md"; then
    ok
else
    bad "doc/reference.md is out of date (run scripts/reference doc/reference.md): $(diff "$top_srcdir/doc/reference.md" "$tmp/ref.md" | head -5)"
fi
# every exported function is in the reference (the shared library, when built)
so="$top_builddir/src/lib/.libs/libwcfit.so"
if [ -f "$so" ] && command -v nm >/dev/null 2>&1; then
    nm -D --defined-only "$so" | awk '$2 == "T" { print $3 }' | sort >"$tmp/exported"
    missing=$(while read -r f; do grep -q "^### \`[^(]*[ *]$f(" "$tmp/ref.md" || echo "$f"; done <"$tmp/exported")
    [ -z "$missing" ] && ok || bad "exported but not in the reference: $(echo $missing)"
    [ -s "$tmp/exported" ] && ok || bad "no exported functions found in $so"
fi
finish

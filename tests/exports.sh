#!/bin/sh
# exports.sh: both libraries export only the wc_ names (the shared one by
# libtool's -export-symbols-regex, the static one by
# scripts/prelink-archive), so that a program linking either sees no
# internal wci_ function and cannot collide with one.
set -u
. "${top_srcdir:?}/tests/lib.sh"
lib="${top_builddir:?}/src/lib/.libs"
command -v nm >/dev/null 2>&1 || { echo "nm not installed: skipped"; exit 77; }
[ -f "$lib/libwcfit.a" ] || [ -f "$lib/libwcfit.so" ] || { echo "no built library: skipped"; exit 77; }
if [ -f "$lib/libwcfit.a" ]; then
    others=$(nm -g --defined-only "$lib/libwcfit.a" | awk 'NF == 3 && $3 !~ /^wc_/ { print $3 }' | sort -u | head -n 5)
    [ -z "$others" ] && ok || bad "the static archive exports $(echo "$others" | tr '\n' ' ')"
    nm -g --defined-only "$lib/libwcfit.a" | grep -q ' T wc_model_load$' && ok || bad "the static archive lost wc_model_load"
fi
if [ -f "$lib/libwcfit.so" ]; then
    others=$(nm -D --defined-only "$lib/libwcfit.so" | awk 'NF == 3 && $3 !~ /^wc_/ { print $3 }' | sort -u | head -n 5)
    [ -z "$others" ] && ok || bad "the shared library exports $(echo "$others" | tr '\n' ' ')"
fi
finish

#!/bin/sh
# python.sh: the Python package (src/python) against the command line, by
# pytest (src/python/tests), on the library just built.  Skipped where
# python3's numpy or pytest is missing, unless WCFIT_REQUIRE_PYTEST=1 (CI).
set -u
. "${top_srcdir:?}/tests/lib.sh"
py=/usr/bin/python3
[ -x "$py" ] || py=python3
if ! "$py" -c "import numpy, pytest" 2>/dev/null; then
    if [ "${WCFIT_REQUIRE_PYTEST:-0}" = 1 ]; then
        bad "python3 with numpy and pytest is required here (apt-get install python3-numpy python3-pytest)"
        finish
    fi
    echo "python.sh: skipped: python3 lacks numpy or pytest (python3-numpy, python3-pytest)"
    exit 77
fi
lib="$top_builddir/src/lib/.libs/libwcfit.so"
[ -f "$lib" ] || { echo "python.sh: skipped: no shared library ($lib)"; exit 77; }
# a sanitizer build's library cannot be loaded into an uninstrumented python3
if ldd "$lib" 2>/dev/null | grep -q 'lib[at]san'; then
    echo "python.sh: skipped: the library is built with a sanitizer"
    exit 77
fi
if PYTHONDONTWRITEBYTECODE=1 WCFIT_LIB="$lib" WCFIT_TOP="$top_srcdir" PYTHONPATH="$top_srcdir/src/python" \
    "$py" -m pytest -q -p no:cacheprovider "$top_srcdir/src/python/tests" >"$tmp/out" 2>&1; then
    ok
else
    bad "pytest: $(tail -n 30 "$tmp/out")"
fi
finish

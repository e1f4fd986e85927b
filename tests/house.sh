#!/bin/sh
# house.sh: the project's house rules that a reader can check by eye:
# no source file over 800 lines, every public header with its thread
# contract, and no library message that names a command-line flag (the library serves the command line, the tests and
# the bindings alike; a flag is the command line's to name).
set -u
. "${top_srcdir:?}/tests/lib.sh"
long=$(cd "$top_srcdir" && for f in src/lib/*.c src/lib/*.h src/lib/wcfit/*.h src/cli/*.c src/cli/*.h; do
    [ -f "$f" ] || continue
    n=$(wc -l <"$f")
    [ "$n" -le 800 ] || echo "$f ($n lines)"
done)
[ -z "$long" ] && ok || bad "over 800 lines: $(echo $long)"
# every public header says what threads may share
silent=$(cd "$top_srcdir" && for f in src/lib/wcfit/*.h; do
    grep -qE 'Threads?( safety)?:' "$f" || echo "$f"
done)
[ -z "$silent" ] && ok || bad "public headers without a thread contract: $(echo $silent)"
flags=$(cd "$top_srcdir" && grep -nE '"([^"\\]|\\.)*(^|[ (])--[a-z]' src/lib/*.c)
[ -z "$flags" ] && ok || bad "library messages naming a flag: $flags"
finish

#!/bin/sh
# trust.sh: no silent wrong answer.  Outputs never destroy an input or
# another output, follow symbolic links, write devices directly and keep
# modes; inputs never block; includes load each file once; the order of
# --set never changes the physics.  Each check provokes the failure it
# guards against.
set -u
. "${top_srcdir:?}/tests/lib.sh"
model="$top_srcdir/params/foam.yaml"
data="$top_srcdir/data/garcia_mendez.csv"
cp -r "$top_srcdir/params" "$tmp/params"
chmod -R u+w "$tmp/params"
m="$tmp/params/foam.yaml"
sum() { cksum "$@" | awk '{ print $1 $2 }'; }
before=$(cat "$tmp"/params/*.yaml "$tmp"/params/*/*.yaml | sum)

# ---- B. outputs never destroy anything ---------------------------------
expect "-o the model" 2 "$WCFIT" peaks "$m" -o "$m"
grep -q "output would overwrite the input" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
expect "-o an included file" 2 "$WCFIT" frf "$m" -o "$tmp/params/occupant/patil.yaml"
ln -s "$m" "$tmp/alias.yaml"
expect "-o a symlink to the model" 2 "$WCFIT" modes "$m" -o "$tmp/alias.yaml"
ln "$m" "$tmp/hard.yaml"
expect "-o a hard link to the model" 2 "$WCFIT" modes "$m" -o "$tmp/hard.yaml"
cp "$data" "$tmp/d.csv"
expect "fit -o the data" 2 "$WCFIT" fit "$m" "$tmp/d.csv" -o "$tmp/d.csv"
expect "fit --write-model the model" 2 "$WCFIT" fit "$m" "$tmp/d.csv" --write-model "$m"
expect "fit -o X --write-model X" 2 "$WCFIT" fit "$m" "$tmp/d.csv" -o "$tmp/x.yaml" --write-model "$tmp/./x.yaml"
grep -q "already an output" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
[ ! -e "$tmp/x.yaml" ] && ok || bad "a refused output was created"
printf '# quantity: acceleration\nfreq_hz,psd\n0.1,1e-3\n100,1e-3\n' >"$tmp/psd.csv"
expect "seat -o the PSD" 2 "$WCFIT" seat "$m" --psd "$tmp/psd.csv" -o "$tmp/psd.csv"
printf 'time_s,displacement_m\n0,0\n0.1,0.01\n' >"$tmp/prof.csv"
expect "transient -o the profile" 2 "$WCFIT" transient "$m" --input "file:$tmp/prof.csv" --duration 0.2 -o "$tmp/prof.csv"
"$WCFIT" sweep "$m" --vary cushion.k=1e4:1e5:3 --shard 0/2 -o "$tmp/s0.csv" 2>/dev/null
"$WCFIT" sweep "$m" --vary cushion.k=1e4:1e5:3 --shard 1/2 -o "$tmp/s1.csv" 2>/dev/null
cp "$tmp/s0.csv" "$tmp/s0.keep"
expect "merge -o a shard" 2 "$WCFIT" merge "$tmp/s0.csv" "$tmp/s1.csv" -o "$tmp/s0.csv"
cmp -s "$tmp/s0.csv" "$tmp/s0.keep" && ok || bad "merge -o a shard changed it"
after=$(cat "$tmp"/params/*.yaml "$tmp"/params/*/*.yaml | sum)
[ "$before" = "$after" ] && ok || bad "an input was modified"
cmp -s "$tmp/d.csv" "$data" && ok || bad "the data were modified"

# through a symbolic link: the link stays, its target gets the output
ln -s real.csv "$tmp/link.csv"
expect "-o a dangling symlink" 0 "$WCFIT" peaks "$m" -o "$tmp/link.csv"
[ -L "$tmp/link.csv" ] && [ -s "$tmp/real.csv" ] && ok || bad "symlink replaced or target not written"
expect "-o the symlink again" 0 "$WCFIT" peaks "$m" --set cushion.k=9e4 -o "$tmp/link.csv"
[ -L "$tmp/link.csv" ] && ok || bad "symlink replaced on rewrite"
"$WCFIT" peaks "$m" --set cushion.k=9e4 >"$tmp/direct.txt"
cmp -s "$tmp/real.csv" "$tmp/direct.txt" && ok || bad "target content"
# devices and FIFOs are written directly; write errors are exit 1
expect "-o /dev/null" 0 "$WCFIT" peaks "$m" -o /dev/null
[ -c /dev/null ] && ok || bad "/dev/null is no longer a device"
if [ -w /dev/full ]; then
    expect "-o /dev/full" 1 "$WCFIT" peaks "$m" -o /dev/full
    grep -q "No space left on device" "$tmp/err" && ok || bad "ENOSPC message: $(cat "$tmp/err")"
fi
mkfifo "$tmp/out.fifo"
cat "$tmp/out.fifo" >"$tmp/from_fifo" &
expect "-o a FIFO" 0 "$WCFIT" peaks "$m" -o "$tmp/out.fifo"
wait
"$WCFIT" peaks "$m" >"$tmp/plain.txt"
cmp -s "$tmp/from_fifo" "$tmp/plain.txt" && ok || bad "FIFO output differs"
[ -p "$tmp/out.fifo" ] && ok || bad "the FIFO was replaced"
"$WCFIT" peaks "$m" -o /dev/stdout >"$tmp/stdout.txt"
cmp -s "$tmp/stdout.txt" "$tmp/plain.txt" && ok || bad "-o /dev/stdout"
# modes: 0666 & ~umask for new files, a replaced file keeps its mode
(umask 022 && "$WCFIT" peaks "$m" -o "$tmp/mode.csv")
[ "$(stat -c %a "$tmp/mode.csv")" = 644 ] && ok || bad "new file mode $(stat -c %a "$tmp/mode.csv"), want 644"
chmod 640 "$tmp/mode.csv"
(umask 077 && "$WCFIT" peaks "$m" -o "$tmp/mode.csv")
[ "$(stat -c %a "$tmp/mode.csv")" = 640 ] && ok || bad "replaced file mode $(stat -c %a "$tmp/mode.csv"), want 640"
# a read-only file is not replaced (as the system says: root may write it)
echo keep >"$tmp/ro.csv"
chmod 444 "$tmp/ro.csv"
if [ "$(id -u)" -ne 0 ]; then
    expect "-o a read-only file" 2 "$WCFIT" peaks "$m" -o "$tmp/ro.csv"
    [ "$(cat "$tmp/ro.csv")" = keep ] && ok || bad "a read-only file was replaced"
fi
# outputs are created before computing: a bad directory fails at once
expect "sweep into a missing directory" 2 "$WCFIT" sweep "$m" --vary cushion.k=1e4:1e6:4000 -o "$tmp/no/dir/s.csv"
expect "write-model into a missing directory" 2 "$WCFIT" fit "$m" "$data" --write-model "$tmp/no/dir/m.yaml"
grep -q "cannot create output" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"

# ---- C. inputs that hang or explode -----------------------------------
mkfifo "$tmp/in.fifo"
expect "FIFO model" 2 timeout 10 "$WCFIT" peaks "$tmp/in.fifo"
grep -q "in.fifo: not a regular file" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
expect "FIFO data" 2 timeout 10 "$WCFIT" fit "$m" "$tmp/in.fifo"
expect "FIFO PSD" 2 timeout 10 "$WCFIT" seat "$m" --psd "$tmp/in.fifo"
expect "FIFO profile" 2 timeout 10 "$WCFIT" transient "$m" --input "file:$tmp/in.fifo" --duration 1
printf 'include: [in.fifo]\n' >"$tmp/inc_fifo.yaml"
expect "FIFO include" 2 timeout 10 "$WCFIT" peaks "$tmp/inc_fifo.yaml"
grep -q "inc_fifo.yaml:1:11: include: .*in.fifo: not a regular file" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
# include fan-out: each file includes the next 10 times; each loads once
mkdir "$tmp/fan"
for i in 0 1 2 3 4 5 6 7 8 9; do
    j=$((i + 1))
    printf 'include: [f%s.yaml, f%s.yaml, f%s.yaml, f%s.yaml, f%s.yaml, f%s.yaml, f%s.yaml, f%s.yaml, f%s.yaml, f%s.yaml]\n' $j $j $j $j $j $j $j $j $j $j >"$tmp/fan/f$i.yaml"
done
printf 'masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], k: 1}]\n' >"$tmp/fan/f10.yaml"
expect "include fan-out" 2 timeout 10 "$WCFIT" peaks "$tmp/fan/f0.yaml"
grep -q "f9.yaml:1:21: '.*f10.yaml' is already included at .*f9.yaml:1:11" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
# the same file under another name is the same file
mkdir "$tmp/twice"
printf 'masses: [{name: a, m: 1}]\nlinks: [{name: l, between: [a, ground], k: 1}]\n' >"$tmp/twice/a.yaml"
ln -s a.yaml "$tmp/twice/b.yaml"
printf 'include: [a.yaml, b.yaml]\n' >"$tmp/twice/top.yaml"
expect "include twice by two names" 2 "$WCFIT" peaks "$tmp/twice/top.yaml"
grep -q "top.yaml:1:19: '.*b.yaml' is already included at .*top.yaml:1:11" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
printf 'include: [top2.yaml]\n' >"$tmp/twice/sub.yaml"
printf 'include: [sub.yaml]\nmasses: [{name: a, m: 1}]\n' >"$tmp/twice/top2.yaml"
expect "include cycle" 2 "$WCFIT" peaks "$tmp/twice/top2.yaml"
grep -q "sub.yaml:1:11: include cycle: .*top2.yaml -> .*sub.yaml -> .*top2.yaml" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
# libyaml's reader errors at their real position
printf 'masses:\n  - {name: a, m: 1}\n  - {name: b\001, m: 2}\n' >"$tmp/ctl.yaml"
expect "control character" 2 "$WCFIT" peaks "$tmp/ctl.yaml"
grep -q "ctl.yaml:3:13: control characters are not allowed" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
printf 'masses:\n  - {name: a, m: 1}\n  - {name: \303\244b\377, m: 2}\n' >"$tmp/utf8.yaml"
expect "bad UTF-8" 2 "$WCFIT" peaks "$tmp/utf8.yaml"
grep -q "utf8.yaml:3:14: invalid" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
# PSD files: the documented header, their own messages and metadata
awk 'BEGIN { print "# quantity: acceleration"; print "freq_hz,psd"; for (i = 0; i <= 50; i++) print 0.4 * 250^(i / 50) "," 1e-3 }' >"$tmp/flat.csv"
expect "PSD with its documented header" 0 "$WCFIT" seat "$m" --psd "$tmp/flat.csv"
sed 's/^2,1e-03/2,-1e-3/; 10s/.*/2.5,-1/' "$tmp/flat.csv" >"$tmp/neg.csv"
expect "negative PSD" 2 "$WCFIT" seat "$m" --psd "$tmp/neg.csv"
grep -q "neg.csv:10:5: psd must be >= 0" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
sed 's/# quantity: acceleration/# kind: peak/' "$tmp/flat.csv" >"$tmp/kind.csv"
expect "PSD with # kind: peak" 2 "$WCFIT" seat "$m" --psd "$tmp/kind.csv"
grep -q "kind.csv:1:1: '# kind:' is for transmissibility data, not a PSD" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
sed '1d' "$tmp/flat.csv" >"$tmp/noq.csv"
expect "PSD without # quantity" 2 "$WCFIT" seat "$m" --psd "$tmp/noq.csv"
grep -q "noq.csv: a PSD file must say what it is" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
printf '# quantity: acceleration\nfreq_hz,transmissibility\n1,1\n2,1\n' >"$tmp/thdr.csv"
expect "PSD with a transmissibility header" 2 "$WCFIT" seat "$m" --psd "$tmp/thdr.csv"
grep -q "thdr.csv:2:9: expected column 'psd'" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
printf '# quantity: acceleration\n# kind: curve\nfreq_hz,transmissibility\n1,1\n' | sed '1d' >"$tmp/q_in_data.csv"
printf '# quantity: acceleration\nfreq_hz,transmissibility\n1,1\n2,1\n3,1.2\n' >"$tmp/q_in_data.csv"
expect "# quantity in transmissibility data" 2 "$WCFIT" fit "$m" "$tmp/q_in_data.csv"
# a PSD that does not cover the band is an error, not a quiet part-result
awk 'BEGIN { print "# quantity: acceleration"; for (i = 0; i <= 20; i++) print 100 + 5 * i ",1e-3" }' >"$tmp/high.csv"
expect "PSD outside the band" 2 "$WCFIT" seat "$m" --psd "$tmp/high.csv"
grep -q "the PSD covers 100..200 Hz, not the whole band 0.5..80 Hz" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
expect "PSD band narrowed to fit" 0 "$WCFIT" seat "$m" --psd "$tmp/high.csv" --fmin 100 --fmax 200

# ---- D. order never changes the physics -------------------------------
# every order of four assignments gives the same numbers
sets="occupant.body_mass=60 occupant.scale_tissue=1 pelvis.m=30 cushion.k=9e4"
ref=""
for order in "1 2 3 4" "2 1 3 4" "4 3 2 1" "3 1 4 2" "2 4 1 3" "1 3 2 4"; do
    args=""
    for i in $order; do args="$args --set $(echo "$sets" | cut -d' ' -f"$i")"; done
    # shellcheck disable=SC2086
    "$WCFIT" peaks "$m" $args >"$tmp/perm.txt" 2>&1
    if [ -z "$ref" ]; then
        cp "$tmp/perm.txt" "$tmp/perm_ref.txt"
        ref=1
        ok
    else
        cmp -s "$tmp/perm.txt" "$tmp/perm_ref.txt" && ok || bad "--set order $order changes the result"
    fi
done
# the scaling is the documented one: masses 60/81.33 of the path values
# (pelvis 30 kg counted), tissue k and c by the same ratio
"$WCFIT" frf "$m" --set occupant.body_mass=60 --set occupant.scale_tissue=1 --fmin 1 --fmax 1 >"$tmp/a.csv"
"$WCFIT" frf "$m" --set occupant.scale_tissue=0 --set occupant.body_mass=60 --fmin 1 --fmax 1 >"$tmp/b.csv"
cmp -s "$tmp/a.csv" "$tmp/b.csv" && bad "scale_tissue=1 after body_mass had no effect" || ok
"$WCFIT" frf "$m" --set occupant.scale_tissue=1 --set occupant.body_mass=60 --fmin 1 --fmax 1 >"$tmp/c.csv"
cmp -s "$tmp/a.csv" "$tmp/c.csv" && ok || bad "body_mass/scale_tissue order"
expect "--set the same path twice" 2 "$WCFIT" peaks "$m" --set cushion.k=1e5 --set cushion.k=2e5
grep -q "cushion.k is set twice" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
# only the final state is checked, not the one after each assignment
expect "--set order-free pair" 0 "$WCFIT" peaks "$m" --set rear_tire_ground.k=0 --set front_tire_ground.k=2e5
expect "--set order-free pair, reversed" 0 "$WCFIT" peaks "$m" --set front_tire_ground.k=2e5 --set rear_tire_ground.k=0
# sweep rows and fit starts follow the same rule
"$WCFIT" sweep "$m" --set occupant.scale_tissue=1 --vary occupant.body_mass=50:90:3 --vary pelvis.m=20:30:2 >"$tmp/sw1.csv"
"$WCFIT" sweep "$m" --set occupant.scale_tissue=1 --vary pelvis.m=20:30:2 --vary occupant.body_mass=50:90:3 >"$tmp/sw2.csv"
# the same (body_mass, pelvis.m) pairs give the same peaks in both orders
grep -v '^#' "$tmp/sw1.csv" | awk -F, 'NR > 1 { print $2 "," $3 "," $4 "," $5 }' | sort >"$tmp/sw1.k"
grep -v '^#' "$tmp/sw2.csv" | awk -F, 'NR > 1 { print $3 "," $2 "," $4 "," $5 }' | sort >"$tmp/sw2.k"
cmp -s "$tmp/sw1.k" "$tmp/sw2.k" && ok || bad "sweep axis order changes the rows"
"$WCFIT" sweep "$m" --set occupant.scale_tissue=1 --set occupant.body_mass=70 --set pelvis.m=30 --vary cushion.c=1689:1689:1 >"$tmp/one.csv"
a=$(grep -v '^#' "$tmp/sw1.csv" | awk -F, 'NR > 1 && $2 == 70 && $3 == 30 { print $4 "," $5 "," $7 }')
b=$(grep -v '^#' "$tmp/one.csv" | awk -F, 'NR > 1 { print $3 "," $4 "," $6 }')
[ -n "$a" ] && [ "$a" = "$b" ] && ok || bad "sweep point (70, 30) '$a' differs from --set '$b'"

# ---- E. never a NaN or infinity with exit 0 ------------------------------
expect "seat --speed 1e300" 2 "$WCFIT" seat "$m" --road C --speed 1e300
[ ! -s "$tmp/out" ] && ok || bad "seat printed before the error"
expect "transient step 1e303" 2 "$WCFIT" transient "$m" --input step:1e303 --duration 0.01
expect "transient step 1e303 --summary" 2 "$WCFIT" transient "$m" --input step:1e303 --duration 0.01 --summary
expect "transient halfsine 1e303" 2 "$WCFIT" transient "$m" --input halfsine:1e303:0.1 --duration 0.01
printf 'time_s,displacement_m\n0,0\n0.1,1e300\n' >"$tmp/huge.csv"
expect "transient profile 1e300" 2 "$WCFIT" transient "$m" --input "file:$tmp/huge.csv" --duration 0.2
expect "weighting 1e-200" 2 "$WCFIT" weighting Wk --freq 1e-200
[ ! -s "$tmp/out" ] && ok || bad "weighting printed a header before the error"
expect "weighting 1,,2" 2 "$WCFIT" weighting Wk --freq 1,,2
[ ! -s "$tmp/out" ] && ok || bad "weighting printed before the error"
expect "weighting trailing comma" 2 "$WCFIT" weighting Wk --freq 1,2,
expect "weighting in range" 0 "$WCFIT" weighting Wk --freq 1e-6,1e6
! grep -qi nan "$tmp/out" && ok || bad "weighting printed nan: $(cat "$tmp/out")"
expect "seat band out of range" 2 "$WCFIT" seat "$m" --road C --speed 2 --fmin 1e-200
# frequencies far out of any body's range are an input error, not a
# "singular" impedance after w^2 m overflowed
for cmd in frf peaks sweep; do
    extra=""
    [ $cmd = sweep ] && extra="--vary cushion.k=1e4:1e5:2"
    # shellcheck disable=SC2086
    expect "$cmd at 1e200 Hz" 2 "$WCFIT" $cmd "$m" --fmin 1e200 --fmax 1e201 --df 1e200 $extra
    grep -q "frequencies must be within 1e-06..1e+06 Hz" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
done
expect "seat --duration 1e308" 2 "$WCFIT" seat "$m" --road H --speed 999 --duration 1e308
printf 'freq_hz,transmissibility\n1e300,1\n2e300,1.1\n3e300,1.2\n4e300,1\n' >"$tmp/far.csv"
expect "data at 1e300 Hz" 2 "$WCFIT" fit "$m" "$tmp/far.csv"
grep -q "far.csv:2:1: frequency must be within 1e-06..1e+06 Hz" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
# values beyond any body or wheelchair are input errors, before they overflow
expect "k = 1e300" 2 "$WCFIT" modes "$m" --set cushion.k=1e300
grep -q "cushion.k must be at most 1e+20, got 1e+300" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
expect "c = 1e308" 2 "$WCFIT" frf "$m" --set cushion.c=1e308
expect "m = 1e-300" 2 "$WCFIT" frf "$m" --set head.m=1e-300
grep -q "head.m must be within 1e-09..1e+12 kg" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
expect "body mass 1e300" 2 "$WCFIT" frf "$m" --set occupant.body_mass=1e300
# values that would overflow are an input error at their position, never NaN
printf 'masses: [{name: a, m: 1}]\nlinks:\n  - {name: g1, between: [a, ground], k: 1.7e308}\n  - {name: g2, between: [a, ground], k: 1.7e308, c: 1}\n' >"$tmp/ovf.yaml"
for cmd in frf peaks modes; do
    expect "overflowing stiffness ($cmd)" 2 "$WCFIT" $cmd "$tmp/ovf.yaml"
    grep -q "ovf.yaml:3:41: k must be at most 1e+20, got 1.7e+308" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
done
# an undamped resonance is infinite at its frequency, said so, exit 0
printf 'masses: [{name: a, m: 2}]\nlinks: [{name: g, between: [a, ground], k: 800}]\nobservables: {t: {num: a}}\n' >"$tmp/undamped.yaml"
expect "peaks of an undamped model" 0 "$WCFIT" peaks "$tmp/undamped.yaml" --fmin 1 --fmax 5 --format csv
[ "$(awk -F, '$1 == "a" { print $2 }' "$tmp/out")" = inf ] && ok || bad "undamped peak: $(cat "$tmp/out")"
close "$(awk -F, '$1 == "t" { print $3 }' "$tmp/out")" 3.18309886184 1e-10 && ok || bad "undamped frequency (sqrt(400)/2pi): $(cat "$tmp/out")"
grep -q "warning: 1 undamped resonance in range (the first at 3.183098862 Hz)" "$tmp/err" && ok || bad "undamped warning: $(cat "$tmp/err")"
! grep -qi nan "$tmp/out" && ok || bad "nan printed: $(cat "$tmp/out")"
# ... and a damped model's peaks are finite
expect "peaks of the foam model" 0 "$WCFIT" peaks "$m" --format csv
! grep -q 'inf\|nan' "$tmp/out" && ok || bad "foam peaks: $(cat "$tmp/out")"

# ---- F. physics edges ----------------------------------------------------
# a badly scaled, well-posed model is solved by both methods
printf 'masses: [{name: a, m: 1}, {name: b, m: 1}]\nlinks:\n  - {name: g, between: [a, ground], k: 1e15, c: 1}\n  - {name: ab, between: [a, b], k: 1e-3, c: 1e-4}\nobservables: {t: {num: b, den: a}}\n' >"$tmp/scaled.yaml"
expect "badly scaled, direct" 0 "$WCFIT" peaks "$tmp/scaled.yaml" --fmin 0.001 --fmax 0.01 --df 0.0001 --format csv
cp "$tmp/out" "$tmp/scaled_direct.csv"
# one mass on a moving base: peak sqrt(1 + (2z)^2) / (2 z sqrt(1 - z^2)) nearly
close "$(awk -F, '$1 == "t" { print $3 }' "$tmp/out")" 0.00503292121 1e-4 && ok || bad "badly scaled peak frequency: $(cat "$tmp/out")"
expect "badly scaled, modal" 0 "$WCFIT" peaks "$tmp/scaled.yaml" --fmin 0.001 --fmax 0.01 --df 0.0001 --format csv --method modal
close "$(awk -F, '$1 == "t" { print $2 }' "$tmp/out")" "$(awk -F, '$1 == "t" { print $2 }' "$tmp/scaled_direct.csv")" 1e-9 && ok || bad "modal and direct differ"
! grep -qi nan "$tmp/err" && ok || bad "nan in a message: $(cat "$tmp/err")"
# phases are in (-180, 180]: never printed as -180
"$WCFIT" frf "$m" --points 2000 --log --fmin 0.01 --fmax 1000 >"$tmp/ph.csv"
awk -F, 'NR > 1 { for (i = 3; i <= NF; i += 2) if ($i <= -180 || $i > 180) { print; exit 1 } }' "$tmp/ph.csv" && ok || bad "a phase out of (-180, 180]"
"$WCFIT" frf "$tmp/scaled.yaml" --points 500 --log --fmin 1e-4 --fmax 10 >"$tmp/ph2.csv"
awk -F, 'NR > 1 { for (i = 3; i <= NF; i += 2) if ($i <= -180 || $i > 180) { print; exit 1 } }' "$tmp/ph2.csv" && ok || bad "a phase out of (-180, 180]: scaled model"
# --vary: every field is checked, domains as --set
for v in cushion.k=1e4:1e6:3:log:x cushion.k=1e4:1e6:log:1:2:3 cushion.k=1e4:1e6:3: cushion.k=1e4:1e6::3 cushion.k=1e4:1e6:log:3 cushion.k=:1e6:3; do
    expect "--vary $v" 2 "$WCFIT" sweep "$m" --vary "$v"
done
expect "--vary k beyond its domain" 2 "$WCFIT" sweep "$m" --vary cushion.k=1e4:1e25:3
expect "--vary m beyond its domain" 2 "$WCFIT" sweep "$m" --vary head.m=1:1e13:3
expect "--bound beyond the domain" 2 "$WCFIT" fit "$m" "$data" --bound cushion.k=1:1e30
expect "--vary body mass 0" 2 "$WCFIT" sweep "$m" --vary occupant.body_mass=0:100:3
grep -q "occupant.body_mass must be > 0, got 0" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
expect "--vary scale_tissue sampled" 2 "$WCFIT" sweep "$m" --vary occupant.scale_tissue=0:1 --lhs 4

# ---- G. a fit says what the data can support ---------------------------
expect "3 parameters to a peak" 0 "$WCFIT" fit "$m" "$data" --param cushion.k --param cushion.c --param pelvis_seat.k --no-screen
grep -q "^warning: underdetermined: 3 free parameters for 2 measured numbers" "$tmp/out" && ok || bad "no underdetermined warning: $(grep -E 'warning|verdict' "$tmp/out")"
grep -q "^verdict: underdetermined (3 parameters, 2 measured numbers): one solution of many" "$tmp/out" && ok || bad "verdict: $(grep verdict "$tmp/out")"
! grep -q "^verdict: the measured peak .* is reached" "$tmp/out" && ok || bad "called reached"
for p in cushion.k cushion.c pelvis_seat.k; do
    grep -q "^bounds:  $p " "$tmp/out" && ok || bad "no bounds printed for $p"
done
expect "3 parameters to a peak, csv" 0 "$WCFIT" fit "$m" "$data" --param cushion.k --param cushion.c --param pelvis_seat.k --no-screen --format csv
grep -q '^warning,"underdetermined: 3 free parameters' "$tmp/out" && ok || bad "csv lacks the warning"
grep -q '^verdict,"underdetermined' "$tmp/out" && ok || bad "csv lacks the verdict: $(grep verdict "$tmp/out")"
[ "$(value "$tmp/out" pelvis_seat.k.upper)" = inf ] && ok || bad "csv lacks unbounded bounds"
expect "3 parameters to a peak, json" 0 "$WCFIT" fit "$m" "$data" --param cushion.k --param cushion.c --param pelvis_seat.k --no-screen --format json
grep -q '"warnings": \["underdetermined' "$tmp/out" && ok || bad "json lacks the warning"
# a curve of 3 points cannot be fitted with 3 parameters at all
"$WCFIT" frf "$m" --set cushion.k=6e4 --set cushion.c=900 --points 3 --log | awk -F, 'NR > 1 { print $1 "," $24 }' >"$tmp/c3.csv"
expect "3 parameters to 3 points" 2 "$WCFIT" fit "$m" "$tmp/c3.csv" --param cushion.k --param cushion.c --param pelvis_seat.k
grep -q "3 data points cannot fit 3 parameters (need at least 4)" "$tmp/err" && ok || bad "3 for 3: $(cat "$tmp/err")"
# two parameters to a peak: exactly determined, said so
expect "2 parameters to a peak" 0 "$WCFIT" fit "$m" "$data" --no-screen
grep -q "^warning: exactly determined: 2 free parameters for 2 measured numbers" "$tmp/out" && ok || bad "2 for 2: $(grep warning "$tmp/out")"
# before and after are like for like: the same parameter count in both
"$WCFIT" frf "$m" --set cushion.k=6e4 --set cushion.c=900 --points 30 --log | awk -F, 'NR > 1 { print $1 "," $24 * (1 + 0.01 * sin(NR)) }' >"$tmp/c30.csv"
expect "curve fit csv" 0 "$WCFIT" fit "$m" "$tmp/c30.csv" --format csv
for q in aic bic chi2 chi2_red epsilon rmse mae r2; do
    [ -n "$(value "$tmp/out" $q)" ] && [ -n "$(value "$tmp/out" ${q}_before)" ] && ok || bad "csv lacks $q or ${q}_before"
done
# aic - bic = 2 p - p ln n, before as after (p = 2, n = 30)
d_after=$(awk -F, '$1 == "aic" { a = $2 } $1 == "bic" { b = $2 } END { print a - b }' "$tmp/out")
d_before=$(awk -F, '$1 == "aic_before" { a = $2 } $1 == "bic_before" { b = $2 } END { print a - b }' "$tmp/out")
near "$d_before" "$(awk 'BEGIN { print 4 - 2 * log(30) }')" 1e-6 && ok || bad "before: aic - bic = $d_before"
near "$d_after" "$d_before" 1e-6 && ok || bad "after: aic - bic = $d_after"
grep -q '^correlation:cushion.k:cushion.c,' "$tmp/out" && ok || bad "csv lacks the correlation"
grep -q '^verdict,fitted; epsilon' "$tmp/out" && ok || bad "csv lacks the verdict"
# the plot does not call a bound-limited result fitted, nor draws its band
if command -v gnuplot >/dev/null 2>&1; then
    expect "plot fit at a bound" 0 env WCFIT="$WCFIT" sh "$top_srcdir/scripts/plot" fit "$m" "$data" "$tmp/pf"
    grep -q 'title "model at the values found (not a fit: cushion.c at a bound' "$tmp/pf/fit.gp" && ok || bad "plot label: $(grep '^plot' "$tmp/pf/fit.gp")"
    ! grep -q 'filledcurves' "$tmp/pf/fit.gp" && ok || bad "plot draws a band"
    expect "plot fit of a curve" 0 env WCFIT="$WCFIT" sh "$top_srcdir/scripts/plot" fit "$m" "$tmp/c30.csv" "$tmp/pf2"
    grep -q 'title "fitted"' "$tmp/pf2/fit.gp" && ok || bad "a real fit is not labelled fitted: $(grep '^plot' "$tmp/pf2/fit.gp")"
fi

finish

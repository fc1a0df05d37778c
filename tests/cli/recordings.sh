#!/usr/bin/env bash
# `stylephase learn` and `stylephase estimate` on damaged and unusual recordings (issue 18):
# no input is ever overwritten, no NaN is written with exit 0, outliers are rejected with the
# row named, unit and time-base mistakes are named, option ranges give exit 2, accuracy
# figures need enough samples and sane events. Every recording is generated here.
# Usage: recordings.sh <path-to-stylephase> <source-dir>
set -u
exe=$1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 2
bad() { echo "FAIL: $*"; fail=1; }

# gen FILE ROWS PERIOD[samples] SEED STYLE [SCALE] [H]: a gait-like recording at 150 Hz,
# joint angles in deg (times SCALE), a heel-strike event at every cycle start and a force
# column; H > 0 adds higher harmonics (3rd to 6th, as knee and ankle have).
gen() {
  awk -v n="$2" -v T="$3" -v s="$4" -v a="$5" -v k="${6:-1}" -v h="${7:-0}" 'BEGIN {
    srand(s); pi = atan2(0, -1)
    print "time,hip,knee,ankle,pelvis,r_hs,r_grf_v"
    for (i = 0; i < n; i++) {
      ph = 2 * pi * i / T; f = i / T - int(i / T)
      hs = (i == 0 || int(i / T) > int((i - 1) / T)) ? 1 : 0
      grf = f < 0.6 ? 800 * sin(pi * f / 0.6) : 0
      printf "%.5f,%.4f,%.4f,%.4f,%.4f,%d,%.1f\n", i / 150, \
        k * (30 * sin(ph) + 5 * a * sin(2 * ph + 0.3) + h * 6 * sin(4 * ph) + 0.3 * (rand() - 0.5)), \
        k * (35 + 30 * sin(ph - 1) + 10 * a * sin(2 * ph) + h * (12 * sin(3 * ph + 1) + 8 * sin(5 * ph)) + 0.3 * (rand() - 0.5)), \
        k * (10 * sin(ph + 2) + 4 * a * cos(3 * ph) + h * 8 * sin(6 * ph) + 0.3 * (rand() - 0.5)), \
        k * (4 * a * sin(2 * ph + 0.5) + sin(ph) + 0.3 * (rand() - 0.5)), hs, grf
    }
  }' >"$1"
}
# edit FILE ROW COLUMN VALUE: sets one cell (ROW counts data rows from 1).
edit() { awk -F, -v r="$(($2 + 1))" -v c="$3" -v v="$4" 'NR == r { $c = v } { print }' OFS=, "$1"; }
# no_nan_or_refused RC OUT WHAT: exit 0 with a finite output, or non-zero without one.
no_nan_or_refused() {
  if [ "$1" -eq 0 ]; then
    grep -qiE 'nan|inf' "$2" && bad "$3: NaN/inf written with exit 0"
  else
    [ -e "$2" ] && bad "$3: exit $1 but $2 was written"
  fi
}

cols=hip,knee,ankle,pelvis
gen a.csv 1500 140 1 0.8
gen b.csv 1500 150 2 1.0
gen c.csv 1500 160 3 1.2
gen d.csv 1500 148 4 0.95
"$exe" learn a.csv b.csv c.csv --columns $cols --event r_hs --units deg --restarts 0 -o m.model >learn.out 2>learn.err \
  || bad "learn failed: $(cat learn.err)"
est() { "$exe" estimate --model m.model --units deg "$@"; }
est d.csv --truth r_hs -o clean.csv >clean.out 2>clean.err || bad "estimate failed: $(cat clean.err)"
clean=$(sed -n 's/.*phase RMSE \([0-9.]*\) %.*/\1/p' clean.out)
awk -v r="${clean:-99}" 'BEGIN { exit !(r < 3) }' || bad "clean estimate RMSE ${clean:-none} % >= 3 %"
[ -s clean.err ] && bad "warnings on clean data: $(cat clean.err)"

# 1. -o naming an input: refused (exit 2), the input unchanged. Spellings, symlinks, hard links.
sum=$(md5sum a.csv d.csv m.model)
mkdir sub && ln -s a.csv link.csv && ln d.csv hard.csv
for o in a.csv ./sub/../a.csv "$tmp/a.csv" link.csv; do
  "$exe" learn a.csv b.csv c.csv --columns $cols --event r_hs --units deg --restarts 0 -o "$o" >/dev/null 2>err
  rc=$?
  [ $rc -eq 2 ] && grep -q "is the input" err || bad "learn -o $o: exit $rc: $(cat err)"
done
for o in d.csv hard.csv m.model; do
  est d.csv -o "$o" >/dev/null 2>err
  rc=$?
  [ $rc -eq 2 ] && grep -q "would destroy it" err || bad "estimate -o $o: exit $rc: $(cat err)"
done
mkdir dir && cp d.csv dir/x.csv
"$exe" estimate --table dir -o dir/x.csv >/dev/null 2>err
[ $? -eq 2 ] && grep -q "is the input" err || bad "estimate --table dir -o dir/x.csv: $(cat err)"
[ "$(md5sum a.csv d.csv m.model)" = "$sum" ] || bad "an input was changed"
cmp -s d.csv dir/x.csv || bad "table input changed"

# 2. NaN never written with exit 0.
edit d.csv 500 2 1e50 >big.csv
est big.csv -o o1.csv 2>err; no_nan_or_refused $? o1.csv "a cell of 1e50"
for opt in "--R 1e-300" "--Q 1e300,1e300" "--predict inf" "--initial-phase nan"; do
  rm -f o2.csv
  # shellcheck disable=SC2086
  est d.csv -o o2.csv $opt 2>err
  rc=$?
  [ $rc -eq 2 ] || bad "$opt: exit $rc (expected 2): $(cat err)"
  no_nan_or_refused $rc o2.csv "$opt"
done

# 3. One outlier: rejected, named by its line, and the estimate recovers.
for v in -999999 1e10; do
  edit d.csv 700 3 "$v" >spike.csv
  est spike.csv --truth r_hs -o o3.csv >out 2>err || bad "spike $v: $(cat err)"
  grep -q "spike.csv:701 (t = 4.6.* s): sample rejected as an outlier" err || bad "spike $v not named: $(cat err)"
  r=$(sed -n 's/.*phase RMSE \([0-9.]*\) %.*/\1/p' out)
  awk -v r="${r:-99}" -v c="$clean" 'BEGIN { exit !(r < c + 0.2) }' || bad "spike $v: RMSE ${r:-none} % vs $clean % clean"
done

# 4. Units and time base.
gen rad.csv 1500 148 4 0.95 0.0174533
est rad.csv -o o4.csv 2>err
grep -q "every column moves less than 2 deg.*is the file in rad, read as deg" err || bad "rad as deg: $(cat err)"
awk -F, 'NR > 1 { $3 = $3 * 0.0174533 } { print }' OFS=, d.csv >onerad.csv
est onerad.csv -o o4.csv 2>err
grep -q "column 'knee' moves only .* deg peak to peak.*in rad, read as deg" err || bad "one column in rad: $(cat err)"
awk -F, 'NR > 1 { $1 = NR - 2 } { print }' OFS=, d.csv >frames.csv
est frames.csv -o o4.csv 2>err
grep -q "column 'time' (time) steps by 1.0* per row: if it holds frame numbers or milliseconds" err \
  || bad "frame numbers: $(cat err)"
"$exe" learn a.csv b.csv --units deg --event r_hs -o m2.model >/dev/null 2>err
[ $? -eq 1 ] && grep -q "column 'r_grf_v' reaches .* more than a full turn: not a joint angle" err \
  || bad "force column learned as an angle: $(cat err)"
"$exe" learn frames.csv a.csv b.csv --columns $cols --units deg --event r_hs --restarts 0 -o m3.model >/dev/null 2>err
grep -q "frames.csv: the period is .* s .*a human gait cycle lasts 0.3 to 3 s" err || bad "period in frames: $(cat err)"

# 5. Option ranges: exit 2.
for opt in "--lambda 0" "--lambda -1" "--lambda nan" "--R -1" "--R nan" "--forget-time 0" "--forget-time -1" \
  "--error-time -1" "--style-pull -1" "--initial-omega 0" "--initial-omega -5" "--from nan" "--predict -1" \
  "--Q 0x1A,1" "--units furlong" "--method foo"; do
  # shellcheck disable=SC2086
  est d.csv -o o5.csv $opt >/dev/null 2>err
  rc=$?
  [ $rc -eq 2 ] || bad "estimate $opt: exit $rc, expected 2"
  [ -e o5.csv ] && bad "estimate $opt wrote its output"
done
for opt in "--samples 5000" "--styles 4" "--energy nan" "--restarts -1"; do
  # shellcheck disable=SC2086
  "$exe" learn a.csv b.csv c.csv --columns $cols --units deg --event r_hs -o m5.model $opt >/dev/null 2>err
  rc=$?
  [ $rc -eq 2 ] || bad "learn $opt: exit $rc, expected 2: $(cat err)"
done

# 6. Accuracy reports: enough samples, sane events, nothing written before a refusal.
est d.csv --truth r_hs --from 1e9 -o o6.csv >/dev/null 2>err
[ $? -eq 1 ] && grep -q "too few for an accuracy figure" err || bad "--from 1e9: $(cat err)"
[ -e o6.csv ] && bad "--from 1e9 wrote its output"
awk -F, 'NR > 1 && NR != 2 { $6 = 0 } { print }' OFS=, d.csv >oneevent.csv
est oneevent.csv --truth r_hs -o o6.csv >/dev/null 2>err
[ $? -eq 1 ] && grep -q "need at least two events" err || bad "one event: $(cat err)"
[ -e o6.csv ] && bad "one event: the output was written before the error"
# A missed heel strike (the 5th): named, its cycle left out of the RMSE.
ev5=$(awk -F, 'NR > 1 && $6 == 1 { n++; if (n == 5) { print NR; exit } }' d.csv)
awk -F, -v r="$ev5" 'NR == r { $6 = 0 } { print }' OFS=, d.csv >missed.csv
est missed.csv --truth r_hs -o o6.csv >out 2>err || bad "missed event: $(cat err)"
grep -q "missed.csv:$((ev5 + 148)).*r_hs.*a missed event" err || bad "missed event not named: $(cat err)"
grep -q "1 cycles between 'r_hs' events are off the median" err || bad "missed cycle not left out: $(cat err)"
r=$(sed -n 's/.*phase RMSE \([0-9.]*\) %.*/\1/p' out)
awk -v r="${r:-99}" -v c="$clean" 'BEGIN { exit !(r < c + 0.3) }' || bad "missed event: RMSE ${r:-none} % vs $clean %"
# A contact flag given as the event column (nonzero on every stance sample).
awk -F, 'NR > 1 { $6 = ($7 > 0) ? 1 : 0 } { print }' OFS=, d.csv >flag.csv
est flag.csv --truth r_hs -o o6.csv >/dev/null 2>err
[ $? -eq 1 ] && grep -q "nonzero on adjacent rows.*is it a contact flag" err || bad "contact flag as events: $(cat err)"

# 7. Reading: a 2 s gap named at its own line, hexadecimal, other separators, quoted names.
awk 'NR <= 401 || NR > 701' d.csv >gap.csv
est gap.csv -o o7.csv 2>err
[ $? -eq 1 ] && grep -q "gap.csv:402: column 'time' (time) is not uniformly sampled" err || bad "gap: $(cat err)"
edit d.csv 9 2 0x1A >hex.csv
est hex.csv -o o7.csv 2>err
[ $? -eq 1 ] && grep -q "hex.csv:10:.*column 'hip': '0x1A' is not a number" err || bad "hex: $(cat err)"
tr ',' ';' <d.csv >semi.csv
est semi.csv -o o7.csv 2>err
[ $? -eq 1 ] && grep -q "semi.csv:1:1: the header has no comma but ';'" err || bad "semicolons: $(cat err)"
sed '1s/\([a-z_]*\)/"\1"/g' d.csv >quoted.csv
est quoted.csv -o o7.csv 2>err || bad "quoted header: $(cat err)"

# 8. A long recording (60000 rows, 6.7 min) with the harmonics of knee and ankle: the period
# of its heel strikes, not a multiple (was 194.6 samples, the block-averaged autocorrelation).
gen long.csv 60000 97.3 5 1.0 1 1
gen long2.csv 1500 100 7 1.0 1 1
"$exe" learn long.csv long2.csv --columns $cols --units deg --event r_hs --restarts 0 -o long.model >out 2>err \
  || bad "long learn: $(cat err)"
p=$(awk '$1 == "long.csv" { print $2 }' out)
awk -v p="${p:-0}" 'BEGIN { exit !(p > 96.8 && p < 97.8) }' || bad "long recording: period ${p:-none}, expected 97.3"
[ -s err ] && bad "long recording: warnings: $(cat err)"

# 9. Out of memory (600000 rows need some 70 MB, the program starts in 20 MB of address
# space): a message and exit 1, not "internal error" exit 3. Not under ASan, which
# reserves terabytes of address space.
if ldd "$exe" 2>/dev/null | grep -q libasan; then
  echo "note: out-of-memory check skipped (ASan build)"
else
  gen huge.csv 600000 97.3 6 1.0
  ( ulimit -v 40000; est huge.csv -o o9.csv >/dev/null 2>err ); rc=$?
  [ $rc -eq 1 ] && grep -q "out of memory" err || bad "out of memory: exit $rc: $(cat err)"
  [ -e o9.csv ] && bad "out of memory: output written"
fi
ls ./*.tmp.* >/dev/null 2>&1 && bad "temporary files left: $(ls ./*.tmp.*)"
exit $fail

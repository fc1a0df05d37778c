#!/usr/bin/env bash
# `stylephase estimate` from the command line on the shared running data (skipped with a
# message when it is absent): learn on two runners, estimate a third with each method, check
# the output columns, the printed RMSE, and the messages and exit codes for bad input.
# Usage: estimate.sh <path-to-stylephase> <source-dir>
set -u
exe=$1
cd "$2" || exit 2
data=${SP_SHARED_DATA_DIR:-../shared/data}/gait/fukuchi2017_running
if [ ! -d "$data" ]; then echo "SKIP: no real data at $data"; exit 0; fi
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad() { echo "FAIL: $*"; fail=1; }
cols=pelvis_tilt,r_hip_flex,r_hip_add,r_knee_flex,r_ankle_dorsi,l_hip_flex,l_hip_add,l_knee_flex,l_ankle_dorsi
"$exe" learn "$data"/RBDS002_run*.csv "$data"/RBDS010_run*.csv --event r_hs --units deg --columns $cols \
  -o "$tmp/m.model" >/dev/null 2>"$tmp/err" || bad "learn failed: $(cat "$tmp/err")"
for m in em afo time; do
  "$exe" estimate --model "$tmp/m.model" "$data/RBDS001_run35.csv" --units deg -o "$tmp/$m.csv" \
    --method $m --truth r_hs --predict 0.1 >"$tmp/out" 2>"$tmp/err" || bad "estimate --method $m: $(cat "$tmp/err")"
  rmse=$(sed -n 's/.*phase RMSE \([0-9.]*\) %.*/\1/p' "$tmp/out" | head -1)
  [ -n "$rmse" ] || bad "$m: no RMSE printed: $(cat "$tmp/out")"
  awk -v r="${rmse:-99}" 'BEGIN { exit !(r < 5.0) }' || bad "$m: phase RMSE $rmse % >= 5 %"
  grep -q "converged" "$tmp/out" || bad "$m: no convergence time printed"
done
head -1 "$tmp/em.csv" | grep -q '^t,phase,omega,phase_pred,style_1' || bad "em header: $(head -1 "$tmp/em.csv")"
grep -qi nan "$tmp/em.csv" && bad "NaN in the EM output"
awk -F, 'NR > 1 && ($2 < 0 || $2 >= 6.2831853072) { bad = 1 } END { exit bad }' "$tmp/em.csv" \
  || bad "phase not wrapped to [0, 2 pi)"
# Bad input: a column the model does not know, NaN, a bad method, no units.
cut -d, -f1-4 "$data/RBDS001_run35.csv" >"$tmp/few.csv"
"$exe" estimate --model "$tmp/m.model" "$tmp/few.csv" --units deg -o "$tmp/x.csv" 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "no column 'r_hip_flex' (a channel of the model" "$tmp/err" || bad "missing column: $(cat "$tmp/err")"
awk -F, 'NR == 50 { $5 = "nan" } { print }' OFS=, "$data/RBDS001_run35.csv" >"$tmp/nan.csv"
"$exe" estimate --model "$tmp/m.model" "$tmp/nan.csv" --units deg -o "$tmp/x.csv" 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "nan.csv:50: column 'r_hip_flex' is NaN" "$tmp/err" || bad "NaN: $(cat "$tmp/err")"
"$exe" estimate --model "$tmp/m.model" "$data/RBDS001_run35.csv" --units deg -o "$tmp/x.csv" --method foo 2>"$tmp/err"
[ $? -eq 2 ] || bad "bad method: exit code"
"$exe" estimate --model "$tmp/m.model" "$data/RBDS001_run35.csv" -o "$tmp/x.csv" 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "units unknown" "$tmp/err" || bad "no units: $(cat "$tmp/err")"
# Half the training frequency (time stretched 2x): a clear warning, still no failure.
awk -F, 'NR == 1 { print; next } { $1 = $1 * 2; print }' OFS=, "$data/RBDS001_run35.csv" >"$tmp/slow.csv"
"$exe" estimate --model "$tmp/m.model" "$tmp/slow.csv" --units deg -o "$tmp/x.csv" 2>"$tmp/err" \
  || bad "slow data failed: $(cat "$tmp/err")"
grep -q "outside the range the model" "$tmp/err" || bad "no frequency-range warning: $(cat "$tmp/err")"
exit $fail

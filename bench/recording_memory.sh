#!/usr/bin/env bash
# Peak memory of `stylephase estimate` on a 2 M-row recording and of `stylephase learn` on a
# 1 GB one (issue 18), measured with /usr/bin/time -v for each binary given, in one run on
# the same generated files, so the figures compare builds. Not a CTest test (minutes, GBs).
# The recordings are generated: fukuchi2017_running's layout (time, 13 joint angles in deg,
# contact/event flags, two force columns; 150 Hz, gait period 97.3 samples).
# Usage: bench/recording_memory.sh [WORKDIR] STYLEPHASE [STYLEPHASE_BASELINE]
set -eu
work=${1:?usage: recording_memory.sh WORKDIR STYLEPHASE [BASELINE]}
shift
mkdir -p "$work"
cd "$work"
cols=pelvis_tilt,pelvis_list,pelvis_rotation,r_hip_flex,r_hip_add,r_hip_rot,r_knee_flex,r_ankle_dorsi,l_hip_flex,l_hip_add,l_hip_rot,l_knee_flex,l_ankle_dorsi
# gen FILE ROWS PERIOD SEED
gen() {
  awk -v n="$2" -v T="$3" -v s="$4" 'BEGIN {
    srand(s); pi = atan2(0, -1)
    print "time,pelvis_tilt,pelvis_list,pelvis_rotation,r_hip_flex,r_hip_add,r_hip_rot,r_knee_flex,r_ankle_dorsi,l_hip_flex,l_hip_add,l_hip_rot,l_knee_flex,l_ankle_dorsi,r_contact,l_contact,r_hs,l_hs,r_to,l_to,r_grf_v,l_grf_v"
    for (i = 0; i < n; i++) {
      p = 2 * pi * i / T; f = i / T - int(i / T); g = f + 0.5 - int(f + 0.5)
      printf "%.5f", i / 150
      for (d = 0; d < 13; d++) printf ",%.3f", (5 + 3 * d) * sin(p + 0.5 * d) + 4 * sin(2 * p + d) + 3 * sin(3 * p - d) + rand() - 0.5
      rc = (f < 0.4); lc = (g < 0.4); rh = (i == 0 || int(i / T) > int((i - 1) / T))
      lh = (int(i / T + 0.5) > int((i - 1) / T + 0.5)); rf = rc ? 1500 * sin(pi * f / 0.4) : 0; lf = lc ? 1500 * sin(pi * g / 0.4) : 0
      printf ",%d,%d,%d,%d,0,0,%.1f,%.1f\n", rc, lc, rh, lh, rf, lf
    }
  }' >"$1"
}
[ -f train1.csv ] || { gen train1.csv 3000 95 1; gen train2.csv 3000 100 2; gen train3.csv 3000 105 3; }
[ -f rows2M.csv ] || gen rows2M.csv 2000000 97.3 4
[ -f one_gb.csv ] || gen one_gb.csv 8100000 97.3 5
ls -l rows2M.csv one_gb.csv
peak() {  # peak RSS [MB] and wall time of a command
  /usr/bin/time -v "$@" >time.out 2>time.err || { echo "failed: $*"; tail -3 time.err; }
  awk -F': ' '/Maximum resident/ { rss = $2 / 1024 } /Elapsed/ { t = $2 } END { printf "%8.0f MB  %s\n", rss, t }' time.err
}
for exe in "$@"; do
  echo "== $exe"
  "$exe" learn train1.csv train2.csv train3.csv --columns $cols --units deg --event r_hs -o m.model >/dev/null
  printf "estimate, 2 M rows:   "
  peak "$exe" estimate --model m.model rows2M.csv --units deg --truth r_hs -o est.csv
  printf "learn, 1 GB:          "
  peak "$exe" learn one_gb.csv train1.csv --columns $cols --units deg --event r_hs --restarts 0 -o big.model
  grep -E "^one_gb.csv" time.out || true
done

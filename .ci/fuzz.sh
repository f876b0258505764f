#!/usr/bin/env bash
# Fuzzing (issue 14): builds fuzz/ with Debian's clang in build-fuzz/ (libFuzzer + ASan + UBSan), runs
# every saved regression input once (ctest -L fuzz), then fuzzes each harness for
# WOLFPACK_FUZZ_SECONDS (default 60) at once, one per core, from fuzz/seeds/ plus the examples'
# parameter files and the heads of the recorded files in ../shared/data. Any finding fails, and its
# input is printed (base64) so it can join fuzz/regressions/<harness>/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=${WOLFPACK_FUZZ_SECONDS:-60}
jobs=${WOLFPACK_JOBS:-2}
missing=()
for p in clang libclang-rt-14-dev; do
  [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" = "install ok installed" ] || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then  # as .ci/setup.sh installs the build's packages
  env DEBIAN_FRONTEND=noninteractive apt-get update
  env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}" </dev/null
fi

cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" \
  -DWOLFPACK_FUZZ=ON -DWOLFPACK_BUILD_TESTS=OFF -DWOLFPACK_BUILD_EXAMPLES=OFF -DWOLFPACK_BUILD_BENCHMARKS=OFF \
  -DWOLFPACK_FIRMWARE_CHECKS=OFF -DWOLFPACK_CHECK_HEADERS=OFF >/dev/null
cmake --build build-fuzz -j "$jobs"
ctest --test-dir build-fuzz -L fuzz --output-on-failure

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/io" "$work/params" "$work/found"
cp fuzz/seeds/io/* "$work/io/"
data=../shared/data
seed() {  # seed <harness> <name> <selector byte> <file>: the selector, then the file's first 4 kB
  { printf "\\$(printf %03o "$3")"; head -c 4096 "$4"; } >"$work/$1/$2"
}
if [ -d "$data/euroc_v1_01_easy" ]; then
  seed io euroc_imu_real 0 "$data/euroc_v1_01_easy/mav0/imu0/data.csv"
  seed io euroc_gt_real 1 "$data/euroc_v1_01_easy/groundtruth_V1_01_easy_fullstate_20hz.csv"
  seed io euroc_sensor_real 2 "$data/euroc_v1_01_easy/mav0/imu0/sensor.yaml"
  seed io euroc_tum_real 4 "$data/euroc_v1_01_easy/groundtruth_V1_01_easy_tum_fullrate.txt"
  seed io g2o_intel 5 "$data/posegraphs/intel.g2o"
  seed io g2o_manhattan_repair 15 "$data/posegraphs/manhattan.g2o"
  seed io g2o_garage 5 "$data/posegraphs/parking-garage.g2o"
  seed io mrclam_odometry 6 "$data/mrclam_dataset6/Robot1_Odometry.dat"
  seed io mrclam_measurement 7 "$data/mrclam_dataset6/Robot1_Measurement.dat"
  seed io mrclam_landmarks 8 "$data/mrclam_dataset6/Landmark_Groundtruth.dat"
  seed io mrclam_barcodes 8 "$data/mrclam_dataset6/Barcodes.dat"
  seed io victoria_park 9 "$data/victoria_park/victoria_park.txt"
fi
for f in examples/hello_wolfpack*.json; do seed params "$(basename "$f")" 0 "$f"; done
for f in examples/imu_gnss/*.json; do seed params "$(basename "$f")" 1 "$f"; done

status=0
pids=()
for harness in io params; do
  "build-fuzz/fuzz/${harness}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/found/$harness-" "$work/$harness" >"$work/$harness.log" 2>&1 &
  pids+=($!)
done
for i in "${!pids[@]}"; do
  harness=$([ "$i" -eq 0 ] && echo io || echo params)
  if ! wait "${pids[$i]}"; then status=1; fi
  echo "--- fuzz $harness: $(grep -E '^stat::number_of_executed_units' "$work/$harness.log" | awk '{print $2}') runs in ${seconds} s, corpus $(ls "$work/$harness" | wc -l) inputs"
done
if [ "$status" -ne 0 ] || [ -n "$(ls "$work/found")" ]; then
  for h in io params; do tail -40 "$work/$h.log"; done
  for f in "$work"/found/*; do
    [ -e "$f" ] || continue
    echo "fuzz: finding $(basename "$f") (base64; save it under fuzz/regressions/):"
    base64 -w 0 "$f"
    echo
  done
  exit 1
fi

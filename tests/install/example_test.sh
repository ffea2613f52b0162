#!/bin/bash
# Builds examples/custom_controller out of tree against the Slung installed in
# PREFIX, runs its pd-lift experiment for a few seconds on the Simbody plant
# and checks the HDF5 file:  example_test.sh PREFIX WORKDIR EXAMPLE_DIR [LAUNCHER]
set -eu
prefix=$1 work=$2 example=$3 launcher=${4:-}
build="$work/custom_controller"
rm -rf "$build" && mkdir -p "$build"
cmake -S "$example" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
      ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} > "$build/configure.log"
cmake --build "$build" -j2 > "$build/build.log" || { cat "$build/build.log"; exit 1; }
app="$build/custom_slung"
"$app" list | grep -q '^pd-lift ' || { echo "FAIL: pd-lift is not listed"; exit 1; }
"$app" list | grep -q '^sec5 ' || { echo "FAIL: the built-in sec5 is not listed"; exit 1; }
# The example's own validation, through the CLI's pipeline (exit 65, key named).
set +e
message=$("$app" run pd-lift --set pd.k_p_per_s2=-1 --out "$build/bad.h5" 2>&1)
code=$?
set -e
[[ $code -eq 65 ]] || { echo "FAIL: a negative gain gave exit $code, expected 65"; exit 1; }
grep -qF "slung: config error: pd.k_p_per_s2 = -1 must be a finite number > 0" <<<"$message" ||
  { echo "FAIL: unexpected message: $message"; exit 1; }
"$app" run pd-lift --t-final 4 --out "$build/pd-lift.h5"
/usr/bin/python3 "$(dirname "$0")/check_example_output.py" "$build/pd-lift.h5"

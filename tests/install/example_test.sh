#!/bin/bash
# Builds examples/custom_controller out of tree against the Slung installed in
# PREFIX, flies sec5 with its pd-lift outer loop for a few seconds on the
# Simbody plant and checks the HDF5 file, then runs pd-lift in a campaign and
# views a run, and checks examples/python/pd_lift.py against it:
#   example_test.sh PREFIX WORKDIR EXAMPLE_DIR [LAUNCHER]
set -eu
prefix=$1 work=$2 example=$3 launcher=${4:-}
build="$work/custom_controller"
rm -rf "$build" && mkdir -p "$build"
cmake -S "$example" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
      ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} > "$build/configure.log"
cmake --build "$build" -j2 > "$build/build.log" || { cat "$build/build.log"; exit 1; }
app="$build/custom_slung"
"$app" list --controllers | grep -q '^pd-lift ' || { echo "FAIL: pd-lift is not a listed controller type"; exit 1; }
"$app" list --controllers | grep -q '^path-following ' || { echo "FAIL: path-following is not listed"; exit 1; }
"$app" list | grep -q '^sec5 ' || { echo "FAIL: the built-in sec5 is not listed"; exit 1; }
"$app" config sec5 | grep -qE '^ *k_tip_rate_per_s = 4.0$' || { echo "FAIL: [controller.pd-lift] is not in the config"; exit 1; }
# The type's own keys go through the CLI's checks (exit 65, key named).
set +e
message=$("$app" run sec5 --set controller.type=pd-lift --set controller.pd-lift.k_p_per_s2=-1 \
          --out "$build/bad.h5" 2>&1)
code=$?
set -e
[[ $code -eq 65 ]] || { echo "FAIL: a negative gain gave exit $code, expected 65"; exit 1; }
grep -qF "controller.pd-lift.k_p_per_s2" <<<"$message" || { echo "FAIL: unexpected message: $message"; exit 1; }
[[ ! -e "$build/bad.h5" ]] || { echo "FAIL: a refused config wrote $build/bad.h5"; exit 1; }
"$app" run sec5 --set controller.type=pd-lift --t-final 4 --out "$build/pd-lift.h5"
/usr/bin/python3 "$(dirname "$0")/check_example_output.py" "$build/pd-lift.h5"

# A registered type reaches the campaign's workers and the viewer.
cat > "$build/gains.toml" <<SPEC
experiment = "sec5"
runs = 2
seed = 1
[base]
plant = "kane"
t_final_s = 3.0
controller.type = "pd-lift"
[[vary]]
key = "controller.pd-lift.k_p_per_s2"
uniform = [0.8, 1.2]
SPEC
"$app" campaign run "$build/gains.toml" --out "$build/campaign" -j 2 > "$build/campaign.log" 2>&1 ||
  { cat "$build/campaign.log"; echo "FAIL: the pd-lift campaign failed"; exit 1; }
ok=$(/usr/bin/python3 -c 'import csv, sys; print(sum(r["status"] == "ok" for r in csv.DictReader(open(sys.argv[1]))))' \
     "$build/campaign/summary.csv")
[[ $ok -eq 2 ]] || { cat "$build/campaign/summary.csv"; echo "FAIL: $ok of 2 pd-lift campaign runs ok"; exit 1; }
SLUNG_VIEWER_BUNDLE="$prefix/share/slung/viewer.js" "$app" view "$build/pd-lift.h5" --out "$build/pd-lift.html" > /dev/null
grep -q '"path_error_norm"' "$build/pd-lift.html" || { echo "FAIL: the page has no path error (from /controller)"; exit 1; }

# examples/python/pd_lift.py, the same law in numpy as a slung.OuterLoop of the
# installed Python package, follows the C++ pd-lift over the whole 100 s.
site=$prefix/$(/usr/bin/python3 -c 'import sys; print(f"lib/python{sys.version_info[0]}.{sys.version_info[1]}/dist-packages")')
"$app" run sec5 --set controller.type=pd-lift --set plant=kane --out "$build/pd-lift-kane.h5" > /dev/null
(cd / && PYTHONPATH="$site" /usr/bin/python3 "$example/../python/pd_lift.py" --plant kane \
   --compare "$build/pd-lift-kane.h5" --tolerance 1e-6) ||
  { echo "FAIL: pd_lift.py does not follow the C++ pd-lift to 1e-6 m"; exit 1; }
echo "PASS: pd-lift in run, campaign and view; pd_lift.py within 1e-6 m of it"

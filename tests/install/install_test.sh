#!/bin/bash
# Installs the build tree BUILD into PREFIX (removed first) and checks the
# layout a consumer relies on:  install_test.sh BUILD PREFIX VERSION
set -eu
build=$1 prefix=$2 version=$3
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > /dev/null
fail() { echo "FAIL: $*"; exit 1; }
for f in include/slung/version.h include/slung/math/so3.h include/slung/math/number_format.h \
         lib/libslung_math.a include/slung/systems/leaf_system.h include/slung/plant/simbody_slung_load_plant.h \
         include/slung/control/attitude_tracker.h include/slung/estimation/ude_estimator.h \
         include/slung/experiments/slung_main.h include/slung/sundials/ode_integrator.h \
         include/slung/experiments/run_context.h include/slung/experiments/subcommand.h \
         include/slung/experiments/campaign/campaign_command.h include/slung/experiments/viewer/view_command.h \
         lib/libslung_runtime.a lib/libslung_scenarios.a lib/libslung_campaign.a lib/libslung_viewer.a \
         lib/libslung_cli.a lib/libslung_sundials.so lib/cmake/Slung/SlungConfig.cmake \
         lib/cmake/Slung/SlungConfigVersion.cmake lib/cmake/Slung/SlungTargets.cmake bin/slung \
         share/slung/viewer.js; do
  [[ -e $prefix/$f ]] || fail "$prefix/$f is not installed"
done
# The plant layer's cable kinematics and measurement struct; slung/math/ no
# longer forwards them (0.3).
for h in cable_kinematics slung_load_measurement; do
  [[ -e $prefix/include/slung/plant/$h.h ]] || fail "$prefix/include/slung/plant/$h.h is not installed"
  [[ ! -e $prefix/include/slung/math/$h.h ]] || fail "$prefix/include/slung/math/$h.h is still installed"
done
# Private *_impl.h headers (the Simbody one includes Simbody.h) are not installed.
if find "$prefix/include" -name '*_impl.h' | grep .; then fail "a private *_impl.h header is installed"; fi
# SUNDIALS stays inside libslung_sundials.so: no SUNDIALS header, no exported N_V*.
if grep -rlE '#include <(sundials|cvode|arkode|nvector)/' "$prefix/include"; then fail "an installed header includes SUNDIALS"; fi
if nm -D --defined-only "$prefix/lib/libslung_sundials.so" | grep -E ' (N_V|SUN|CVode|ARKStep|ERKStep)'; then
  fail "libslung_sundials.so exports SUNDIALS symbols"
fi
grep -q "#define SLUNG_VERSION_STRING \"$version\"" "$prefix/include/slung/version.h" || fail "version.h is not $version"
[[ $("$prefix/bin/slung" --version) == "slung $version" ]] || fail "installed slung --version is not 'slung $version'"
# The Python package (loader and C++ core) where Debian's python3 finds it under this prefix.
site=$prefix/$(/usr/bin/python3 -c 'import sys; print(f"lib/python{sys.version_info[0]}.{sys.version_info[1]}/dist-packages")')
ls "$site"/slung/_core*.so > /dev/null 2>&1 || fail "$site/slung/_core*.so is not installed"
[[ -e $site/slung/_run.py ]] || fail "$site/slung/_run.py is not installed"
status=$(cd / && PYTHONPATH=$site /usr/bin/python3 -c \
  'import slung; print(slung.__file__, slung.run("sec5", set={"plant": "kane"}, t_final=0.5).status)')
[[ $status == "$site/slung/__init__.py ok" ]] || fail "the installed slung package: '$status'"
echo "PASS: installed into $prefix"

#!/bin/bash
# Configures tests/install/consumer against the installed Slung in PREFIX with
# PROBE_CASE=CASE (and optional PROBE_REQUEST) and checks the outcome:
#   consumer_test.sh PREFIX WORKDIR CASE REQUEST EXPECT(ok|fail) REGEX
# REGEX must match the configure output (stdout + stderr).
set -u
prefix=$1 work=$2 case=$3 request=$4 expect=$5 regex=$6
src=$(cd "$(dirname "$0")/consumer" && pwd)
build="$work/consumer-$case-$request"
rm -rf "$build"
output=$(cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
               -DPROBE_CASE="$case" -DPROBE_REQUEST="$request" 2>&1)
rc=$?
echo "$output"
if [[ $expect == ok && $rc -ne 0 ]]; then echo "FAIL: configure failed (rc $rc), expected success"; exit 1; fi
if [[ $expect == fail && $rc -eq 0 ]]; then echo "FAIL: configure succeeded, expected an error"; exit 1; fi
# CMake wraps long messages: match on the output with newlines and indentation folded.
if ! tr '\n' ' ' <<<"$output" | tr -s ' ' | grep -Eq -- "$regex"; then
  echo "FAIL: the configure output does not match: $regex"; exit 1
fi
echo "PASS: $case (find_package(Slung $request)) -> $expect"

#!/bin/sh
# Builds weaver-render with AddressSanitizer (LeakSanitizer included) and
# UndefinedBehaviorSanitizer into render-tests/harness/build-sanitize and
# runs the whole CTest suite against it, on lavapipe, with --validation
# where the cases use it. Any sanitizer report fails its test: the test
# environment (tests/CMakeLists.txt, WEAVER_SANITIZE) sets halt_on_error=1
# and exit code 86, which no case accepts, and the scripts also fail on any
# sanitizer text in stderr.
#
#   render-tests/harness/tests/sanitize.sh [CTEST ARGS...]   e.g. -R fuzz_
#
# JOBS (default 2) is the build and test parallelism.
set -eu

harness=$(cd "$(dirname "$0")/.." && pwd)
build=$harness/build-sanitize
jobs=${JOBS:-2}

icd=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
export VK_DRIVER_FILES=$icd VK_ICD_FILENAMES=$icd

cmake -S "$harness" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWEAVER_SANITIZE=ON
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@"

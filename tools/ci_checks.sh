#!/usr/bin/env bash
# The CI checks beyond the README's test command (run by .ci/run after it):
#   1. formatting (tools/check_format.sh, clang-format on every tracked C++ file);
#   2. the unit tests once more, built with AddressSanitizer and UndefinedBehaviorSanitizer
#      (preset asan: RelWithDebInfo, -fsanitize=address,undefined, any report is fatal).
# The release build already compiles with warnings as errors (RELSPH_WERROR in the presets).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

if ! command -v clang-format >/dev/null 2>&1; then
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends clang-format
fi
tools/check_format.sh

# The sanitizer tree: the unit-test executables and the relsph binary they call, no benchmarks.
cmake --preset asan -DRELSPH_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build --preset asan -j "$(nproc)" --target relsph relsph_exact_tests relsph_solver_tests \
  relsph_verification_tests relsph_score_tests
# Not here: the install and Python-module tests (they load the module into an uninstrumented
# interpreter; external.athena_ladders uses it too), the compile-fail tests (no code runs) and
# the allocation counter (it replaces operator new, as the sanitizer does). The fuzz and report
# tests run the sanitized relsph binary.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan -L unit -E '^(install|python|compile_fail|external)|^Allocation' --output-on-failure -j 2

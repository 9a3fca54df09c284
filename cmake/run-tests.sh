#!/usr/bin/env bash
# The test command: installs dependencies, builds (Release), runs every ctest
# test but those labelled slow (`ctest -L slow` runs them), then rebuilds the
# unit and contract suites and the loader fuzz harness with AddressSanitizer
# and UndefinedBehaviorSanitizer and runs them too.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

bash "$root/cmake/setup-debian.sh"

cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j2
ctest --test-dir "$root/build" --output-on-failure -j2 -LE slow

cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSOCCERBIPED_SANITIZE=address,undefined \
  -DSOCCERBIPED_PACKAGE_TEST=OFF
cmake --build "$root/build-asan" -j2 --target soccerbiped_unit_tests soccerbiped_contract_tests \
  soccerbiped_fuzz_loaders
ctest --test-dir "$root/build-asan" -L "unit|contract|fuzz" --output-on-failure -j2

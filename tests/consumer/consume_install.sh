#!/usr/bin/env bash
# A filter-only build of navd (NAVD_ALL=OFF: Eigen and GeographicLib only, no
# tests, benchmarks or transports), installed into a scratch prefix, then a
# separate project configured against that prefix with find_package(navd),
# built and run. Usage: consume_install.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
cmake -S "$src" -B "$work/navd" -DNAVD_ALL=OFF -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$work/prefix" >/dev/null
cmake --build "$work/navd" -j2 >/dev/null
cmake --install "$work/navd" >/dev/null
test -f "$work/prefix/lib/cmake/navd/navdConfig.cmake"
test -f "$work/prefix/include/navd/filter/navigator.h"
if [ -e "$work/prefix/include/navd/drivers" ]; then echo "a filter-only install has the drivers" >&2; exit 1; fi
cmake -S "$src/tests/consumer/project" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/consumer"

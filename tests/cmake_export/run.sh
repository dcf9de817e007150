#!/usr/bin/env bash
# The consumer test (ctest ConsumerOfTheInstalledPackage): install the build
# into a temporary prefix, then build and run a small program against it,
# once with find_package(asmplan) and once with pkg-config. Both must print
# the simple product's counts and best cost.
#   run.sh BUILD_DIR SOURCE_DIR [FLAGS]   (FLAGS: compile and link flags of both programs)
set -euo pipefail
build=$1 source=$2 flags=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
expected="12 nodes, 15 hyperarcs, 8 trees, 10 sequences, best cost 11"
cmake -S "$source/tests/cmake_export" -B "$work/cmake" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" > "$work/configure.log"
cmake --build "$work/cmake" > "$work/build.log"
got=$("$work/cmake/consumer" "$source/assets/products/simple")
[[ "$got" == "$expected" ]] || { echo "find_package(asmplan): got \"$got\", expected \"$expected\""; exit 1; }
echo "find_package(asmplan): $got"
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
# shellcheck disable=SC2046,SC2086
c++ -std=c++20 -O1 $flags "$source/tests/cmake_export/consumer.cpp" -o "$work/consumer-pc" $(pkg-config --cflags --libs asmplan)
got=$("$work/consumer-pc" "$source/assets/products/simple")
[[ "$got" == "$expected" ]] || { echo "pkg-config asmplan: got \"$got\", expected \"$expected\""; exit 1; }
echo "pkg-config asmplan: $got"

#!/usr/bin/env bash
# Installs the built engine into a temporary prefix, builds the consumer
# project against it with find_package(studyrun), runs one case; then checks
# that another project can add_subdirectory() the source tree (configure).
set -euo pipefail
source_dir="$1" build_dir="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$source_dir/tests/packaging/consumer" -B "$work/consumer" "${generator[@]}" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer" >/dev/null
output="$("$work/consumer/consumer" "$work/c.db")"
echo "$output"
grep -q "whip 7.777 Hz" <<<"$output"
grep -q "stored 1 case" <<<"$output"
test -x "$work/prefix/bin/studyrun"
"$work/prefix/bin/studyrun" status "$work/c.db" | grep -q "done 1"

mkdir -p "$work/parent"
cat > "$work/parent/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.20)
project(parent LANGUAGES CXX)
add_subdirectory("$source_dir" studyrun)
add_executable(uses_engine "$source_dir/tests/packaging/consumer/main.cc")
target_link_libraries(uses_engine PRIVATE studyrun::engine)
CMAKE
cmake -S "$work/parent" -B "$work/parent/build" "${generator[@]}" >/dev/null
echo "add_subdirectory: configured"

#!/usr/bin/env bash
# The layer check passes on the tree and fails, naming the line, on an
# include against the graph and on a stray third-party header.
set -euo pipefail
source_dir="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
check() { cmake -DENGINE_DIR="$1" -P "$source_dir/cmake/CheckLayers.cmake" 2>&1; }
check "$source_dir/engine" >/dev/null
cp -r "$source_dir/engine" "$work/upward"
echo '#include "engine/store/sqlite.h"' >> "$work/upward/model/model.cc"
if out="$(check "$work/upward")"; then echo "an upward include passed"; exit 1; fi
grep -q "model may not include store" <<<"$out"
cp -r "$source_dir/engine" "$work/sideways"
echo '#include "engine/transient/config.h"' >> "$work/sideways/analytic/receptance.h"
if out="$(check "$work/sideways")"; then echo "analytic including transient passed"; exit 1; fi
grep -q "analytic may not include transient" <<<"$out"
cp -r "$source_dir/engine" "$work/stray"
echo '#include <sqlite3.h>' >> "$work/stray/study/plan.cc"
if out="$(check "$work/stray")"; then echo "a stray sqlite3.h passed"; exit 1; fi
grep -q "study may not use sqlite3.h" <<<"$out"
echo "layer check: passes the tree, refuses all three violations"

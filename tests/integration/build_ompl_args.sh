#!/usr/bin/env bash
# cluster/build-ompl.sh, ompl-sources.sh and tree-from-bare.py refuse what they cannot build or
# assemble (exit 2, naming the folder or file), before any CMake runs: no OMPL is built here.
source "$(dirname "$0")/lib.sh"
CLUSTER=$SOURCE_DIR/cluster

# A cmake that leaves a mark: none of the refusals may get as far as configuring.
mkdir -p "$SCRATCH/bin"
printf '#!/bin/sh\ntouch "%s/cmake-ran"\nexit 1\n' "$SCRATCH" >"$SCRATCH/bin/cmake"
chmod +x "$SCRATCH/bin/cmake"
export PATH=$SCRATCH/bin:$PATH
build() { expect_exit 2 bash "$CLUSTER/build-ompl.sh" "$@"; }

build
expect_output "usage:"
build "$SCRATCH/nowhere" "$SCRATCH/prefix"
expect_output "SRC $SCRATCH/nowhere is not a folder"
mkdir -p "$SCRATCH/empty"
build "$SCRATCH/empty" "$SCRATCH/prefix"
expect_output "has no CMakeLists.txt"
mkdir -p "$SCRATCH/other"
echo 'project(other VERSION 1.0)' >"$SCRATCH/other/CMakeLists.txt"
build "$SCRATCH/other" "$SCRATCH/prefix"
expect_output "names no OMPL version"

# OMPL trees as far as the script reads them: a CMakeLists.txt and external/vamp.
mkdir -p "$SCRATCH/ompl-1.6.0" "$SCRATCH/src/ompl-2.0.2/external/vamp"
echo 'project(ompl VERSION 1.6.0 LANGUAGES CXX)' >"$SCRATCH/ompl-1.6.0/CMakeLists.txt"
echo 'project(ompl VERSION 2.0.2 LANGUAGES CXX)' >"$SCRATCH/src/ompl-2.0.2/CMakeLists.txt"
ompl2=$SCRATCH/src/ompl-2.0.2
build "$ompl2" "$SCRATCH/prefix" --frobnicate
expect_output "unknown argument --frobnicate"
build "$ompl2" "$SCRATCH/prefix" --jobs
expect_output "--jobs needs a value"
build "$ompl2" "$SCRATCH/prefix" --jobs many
expect_output "--jobs many is not a positive number"
build "$SCRATCH/ompl-1.6.0" "$SCRATCH/prefix" --with-vamp
expect_output "OMPL 1.6.0 has no VAMP"
build "$ompl2" "$SCRATCH/prefix" --with-vamp
expect_output "external/vamp is empty"
echo 'project(vamp)' >"$ompl2/external/vamp/CMakeLists.txt"
build "$ompl2" "$SCRATCH/prefix" --with-vamp
expect_output "$SCRATCH/src/vamp-deps/CPM_0.40.1.cmake is missing"
mkdir -p "$SCRATCH/deps/nigh/src" "$SCRATCH/deps/pdqsort" "$SCRATCH/deps/SIMDxorshift/src"
touch "$SCRATCH/deps/CPM_0.40.1.cmake"
build "$ompl2" "$SCRATCH/prefix" --with-vamp --deps "$SCRATCH/deps"
expect_output "$SCRATCH/deps/pdqsort/pdqsort.h is missing"
[ ! -e "$SCRATCH/cmake-ran" ] || fail "build-ompl.sh ran cmake after a refusal"

# With everything in place it gets as far as CMake (the stub's failure), with VAMP's options.
touch "$SCRATCH/deps/pdqsort/pdqsort.h"
expect_exit 1 bash "$CLUSTER/build-ompl.sh" "$ompl2" "$SCRATCH/prefix" --with-vamp \
    --deps "$SCRATCH/deps" --build "$SCRATCH/build"
[ -e "$SCRATCH/cmake-ran" ] || fail "build-ompl.sh did not run cmake with its sources in place"
cmp -s "$SCRATCH/deps/CPM_0.40.1.cmake" "$SCRATCH/build/external/vamp/cmake/CPM.cmake" ||
    fail "CPM.cmake was not put where VAMP's CMake looks for it"

# ompl-sources.sh names the mirror it lacks; tree-from-bare.py writes a commit's files and
# refuses a revision the repository lacks.
expect_exit 2 bash "$CLUSTER/ompl-sources.sh" "$SCRATCH/mirrors" 2.0.2 "$SCRATCH/out"
expect_output "$SCRATCH/mirrors/ompl+ompl/repo is missing (fetch github:ompl/ompl)"
git init -q "$SCRATCH/work"
mkdir -p "$SCRATCH/work/sub"
echo one >"$SCRATCH/work/sub/file.txt"
printf '#!/bin/sh\n' >"$SCRATCH/work/run.sh"
chmod +x "$SCRATCH/work/run.sh"
git -C "$SCRATCH/work" add -A
git -C "$SCRATCH/work" -c user.name=t -c user.email=t@t commit -qm one
git clone -q --bare "$SCRATCH/work" "$SCRATCH/bare.git"
expect_exit 0 python3 "$CLUSTER/tree-from-bare.py" "$SCRATCH/bare.git" HEAD "$SCRATCH/tree"
expect_output "2 files written into $SCRATCH/tree, 0 missing"
[ "$(cat "$SCRATCH/tree/sub/file.txt")" = one ] || fail "tree-from-bare.py wrote another file"
[ -x "$SCRATCH/tree/run.sh" ] || fail "tree-from-bare.py lost the executable bit"
expect_exit 2 python3 "$CLUSTER/tree-from-bare.py" "$SCRATCH/bare.git" v9.9 "$SCRATCH/tree"
expect_output "has no v9.9"
echo "build_ompl_args: ok"

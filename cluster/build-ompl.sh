#!/usr/bin/env bash
# Builds OMPL from a source tree into a prefix with no network (docs/install.md): the C++ library
# and its CMake package, no Python bindings, no OMPL tests. With --with-vamp (OMPL 2.x) also
# VAMP, its CMake package and OMPL's demo_VAMPMotionBenchmaker, installed into PREFIX/bin.
#   build-ompl.sh SRC PREFIX [--with-vamp] [--deps DIR] [--build DIR] [--jobs N] [--portable]
# --deps DIR holds what VAMP's CMake would download: CPM_0.40.1.cmake and the source trees nigh/,
# pdqsort/ and SIMDxorshift/ (default: SRC/../vamp-deps, where cluster/ompl-sources.sh puts them).
# --portable: VAMP_PORTABLE_BUILD (AVX2, FMA, BMI2) instead of the build machine's -march=native.
set -euo pipefail

usage() {
    echo "usage: $0 SRC PREFIX [--with-vamp] [--deps DIR] [--build DIR] [--jobs N] [--portable]" >&2
    exit 2
}
fail() {
    echo "$0: $*" >&2
    exit 2
}
[ $# -ge 2 ] || usage
src=$1 prefix=$2
shift 2
with_vamp=0 portable=OFF jobs=2 deps="" build=""
while [ $# -gt 0 ]; do
    case $1 in
        --with-vamp) with_vamp=1 ;;
        --portable) portable=ON ;;
        --deps | --build | --jobs)
            [ $# -ge 2 ] || fail "$1 needs a value"
            case $1 in
                --deps) deps=$2 ;;
                --build) build=$2 ;;
                --jobs) jobs=$2 ;;
            esac
            shift
            ;;
        *) fail "unknown argument $1" ;;
    esac
    shift
done
[[ $jobs =~ ^[1-9][0-9]*$ ]] || fail "--jobs $jobs is not a positive number"
[ -d "$src" ] || fail "SRC $src is not a folder"
src=$(realpath "$src")
[ -f "$src/CMakeLists.txt" ] || fail "SRC $src has no CMakeLists.txt (an OMPL source tree has)"
version=$(sed -n 's/^project(ompl VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
[ -n "$version" ] || fail "$src/CMakeLists.txt names no OMPL version: not OMPL's sources"
[[ $prefix = /* ]] || prefix=$PWD/$prefix
for tool in cmake make c++; do
    command -v $tool >/dev/null || fail "$tool is missing (cluster/install-debian-deps.sh)"
done
build=${build:-$src/build-$(basename "$prefix")}

args=(-S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix"
    -DCMAKE_INSTALL_RPATH="$prefix/lib" -DCMAKE_BUILD_WITH_INSTALL_RPATH=ON
    -DOMPL_BUILD_PYTHON_BINDINGS=OFF -DOMPL_BUILD_PYTESTS=OFF -DOMPL_BUILD_TESTS=OFF
    -DOMPL_REGISTRATION=OFF -DFETCHCONTENT_FULLY_DISCONNECTED=ON)
if command -v ccache >/dev/null; then
    args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
targets=(ompl)
if [ $with_vamp -eq 1 ]; then
    [ "${version%%.*}" -ge 2 ] || fail "OMPL $version has no VAMP (OMPL 2.0 brought it)"
    [ -f "$src/external/vamp/CMakeLists.txt" ] ||
        fail "$src/external/vamp is empty: the vamp submodule (cluster/ompl-sources.sh fills it)"
    deps=${deps:-$(dirname "$src")/vamp-deps}
    for need in CPM_0.40.1.cmake nigh/src pdqsort/pdqsort.h SIMDxorshift/src; do
        [ -e "$deps/$need" ] || fail "$deps/$need is missing (VAMP's dependencies, --deps DIR)"
    done
    deps=$(realpath "$deps")
    # VAMP's CMake downloads CPM.cmake unless the file is there already with the expected hash.
    mkdir -p "$build/external/vamp/cmake"
    cp "$deps/CPM_0.40.1.cmake" "$build/external/vamp/cmake/CPM.cmake"
    args+=(-DOMPL_BUILD_VAMP=ON -DVAMP_BUILD_PYTHON_BINDINGS=OFF -DVAMP_PORTABLE_BUILD=$portable
        -DOMPL_BUILD_DEMOS=ON -DCPM_nigh_SOURCE="$deps/nigh" -DCPM_pdqsort_SOURCE="$deps/pdqsort"
        -DCPM_SIMDxorshift_SOURCE="$deps/SIMDxorshift")
    targets+=(simdxorshift demo_VAMPMotionBenchmaker)
else
    args+=(-DOMPL_BUILD_VAMP=OFF -DOMPL_BUILD_DEMOS=OFF)
fi

mkdir -p "$build"
cmake "${args[@]}"
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
cmake --install "$build"
if [ $with_vamp -eq 1 ]; then
    install -D -m 755 "$build/demos/demo_VAMPMotionBenchmaker" "$prefix/bin/demo_VAMPMotionBenchmaker"
    # VAMP's installed headers include its header-only dependencies, which its install leaves
    # out: put them where its headers' include directory is.
    vamp_include=$prefix/include/ompl-${version%.*}/vamp
    install -m 644 "$deps/pdqsort/pdqsort.h" "$deps"/SIMDxorshift/include/*.h "$vamp_include/"
    cp -r "$deps/nigh/src/nigh" "$vamp_include/"
fi
echo "build-ompl: OMPL $version in $prefix"

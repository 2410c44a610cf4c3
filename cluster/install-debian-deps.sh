#!/usr/bin/env bash
# Installs what bench_mpi needs from Debian 12's archive: what building and running it takes,
# and with --tests also what its test suite takes. Idempotent: when every package is already
# there it changes nothing (and needs no network). Run as root (or with sudo).
#   bash cluster/install-debian-deps.sh [--tests] [--ompl-source]
# --ompl-source: also what building OMPL from its sources takes (cluster/build-ompl.sh).
set -euo pipefail

# Building bench_mpi and running a job (jobs/quickstart.sh).
build_packages=(
    cmake g++ make pkg-config
    # libraries bench_mpi links
    libompl-dev libfcl-dev libassimp-dev libeigen3-dev libopenmpi-dev openmpi-bin
    libsqlite3-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
    libboost-dev  # Boost.Math's distributions (header-only) for the statistics
    libcli11-dev
    # robots (docs/robots.md): URDF, forward kinematics, SRDF, MoveIt's YAML files
    liburdfdom-dev liborocos-kdl-dev libtinyxml2-dev libyaml-cpp-dev
    # plotly.js, taken into the binary for `bench_mpi report` (packed with gzip and base64), and
    # zlib, which packs the page's data alike
    python3-plotly gzip coreutils zlib1g-dev
    # lscpu and /proc readers, for what a worker says of its node
    util-linux procps
)

# The test suite (tests/run.sh), on top of the above.
test_packages=(
    libgtest-dev libgmock-dev libbenchmark-dev clang-format python3
    # the statistics tests' oracle (/usr/bin/python3 with scipy and numpy)
    python3-scipy
    # OMPL's reference log reader (ompl_benchmark_statistics) and the sqlite3 shell
    ompl-demos sqlite3
    # network namespaces and ss for the cluster tests (Slurm itself: install-slurm-for-tests.sh)
    iproute2
    # the .deb (cpack runs dpkg-shlibdeps, which needs file) and man -l for the install tests
    dpkg-dev file man-db
    # the browser the report's test opens its pages in
    chromium
    # the report page's script: its linter, and TypeScript, which checks it and the C++ against
    # the page's data contract (docs/report-data.md); both bring Debian's nodejs where no node
    # is installed
    eslint node-typescript
)

# OMPL from its sources (cluster/build-ompl.sh, ompl-sources.sh), on top of the build packages:
# OMPL 2's one dependency that bench_mpi's do not bring, and what assembles a source tree.
ompl_source_packages=(libboost-program-options-dev git python3)

packages=("${build_packages[@]}")
for flag in "$@"; do
    case $flag in
        --tests) packages+=("${test_packages[@]}") ;;
        --ompl-source) packages+=("${ompl_source_packages[@]}") ;;
        *)
            echo "usage: $0 [--tests] [--ompl-source]" >&2
            exit 2
            ;;
    esac
done

missing=()
for package in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$package")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    echo "install-debian-deps: all ${#packages[@]} packages are installed"
    exit 0
fi

echo "install-debian-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"

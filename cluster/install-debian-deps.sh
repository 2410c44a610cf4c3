#!/usr/bin/env bash
# Installs what bench_mpi needs from Debian 12's archive. Idempotent: when every package is
# already there it changes nothing (and needs no network). Run as root (or with sudo).
set -euo pipefail

packages=(
    # build and test tools
    cmake g++ make pkg-config libgtest-dev libgmock-dev libbenchmark-dev clang-format python3
    # the statistics tests' oracle (/usr/bin/python3 with scipy and numpy)
    python3-scipy
    # libraries bench_mpi links
    libompl-dev libfcl-dev libassimp-dev libeigen3-dev libopenmpi-dev openmpi-bin
    libsqlite3-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
    libboost-dev  # Boost.Math's distributions (header-only) for the statistics
    libcli11-dev
    # OMPL's reference log reader (ompl_benchmark_statistics), the sqlite3 shell, lscpu
    ompl-demos sqlite3 util-linux procps
    # network namespaces and ss for the cluster tests (Slurm itself: install-slurm-for-tests.sh)
    iproute2
    # the .deb (cpack runs dpkg-shlibdeps, which needs file) and man -l for the install tests
    dpkg-dev file man-db
    # plotly.js, taken into the binary for `bench_mpi report` (packed with gzip and base64);
    # the browser the report's test opens its pages in
    python3-plotly gzip coreutils chromium
    # the report page's script: its linter, and TypeScript, which checks it and the C++ against
    # the page's data contract (docs/report-data.md); both bring Debian's nodejs where no node
    # is installed
    eslint node-typescript
)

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

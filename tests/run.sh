#!/usr/bin/env bash
# The whole test suite, from a fresh Debian 12 machine: installs what is needed, builds with
# warnings as errors and runs every test (unit, integration, MPI, format), then builds with
# AddressSanitizer + UndefinedBehaviorSanitizer and runs the unit tests again.
#   bash tests/run.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash cluster/install-debian-deps.sh --tests

parallel=$(nproc)
cmake -S . -B build/test -DBENCH_MPI_WERROR=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build/test -j"$parallel"
(cd build/test && ctest --output-on-failure -j"$parallel")

cmake -S . -B build/sanitize -DBENCH_MPI_WERROR=ON -DBENCH_MPI_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug
cmake --build build/sanitize -j"$parallel"
(cd build/sanitize && ctest -L unit --output-on-failure -j"$parallel")
echo "tests/run.sh: all tests passed"

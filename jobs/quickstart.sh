#!/usr/bin/env bash
# From a fresh Debian 12 machine: installs what bench_mpi needs, builds it, and runs the
# default job (jobs/quick2d.cfg) under mpirun: a master and two workers (the job ends with its
# summary tables), and writes the HTML report of its database.
#   bash jobs/quickstart.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash cluster/install-debian-deps.sh

# bench_mpi alone: the tests (tests/run.sh) are not what a first job needs.
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF
cmake --build build/release -j"$(nproc)" --target bench_mpi

# The master is one rank more than there are cores (it sleeps while it waits), and root
# needs Open MPI's explicit consent.
flags=(--oversubscribe)
[ "$(id -u)" -ne 0 ] || flags+=(--allow-run-as-root)
out="build/quickstart/quick2d-$(date +%Y%m%d-%H%M%S)"
mkdir -p build/quickstart
mpirun -n 3 "${flags[@]}" build/release/bench_mpi --out "$out" jobs/quick2d.cfg
echo
echo "Results: $out.db (SQLite, ompl_benchmark_statistics' schema) and $out.log (OMPL log)."
build/release/bench_mpi report "$out.db"
echo "Open $out.html in a browser: every plot of the study, with its statistics."

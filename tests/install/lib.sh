# Helpers for the install tests (bash): this build installed into a prefix of the test's own,
# used from a folder outside the source tree. CTest sets BENCH_MPI_BUILD_DIR besides what
# ../integration/lib.sh needs.
source "$(dirname "${BASH_SOURCE[0]}")/../integration/lib.sh"

BUILD_DIR=${BENCH_MPI_BUILD_DIR:?run through ctest}
PREFIX=$SCRATCH/prefix
case $SCRATCH/ in
"$SOURCE_DIR"/* | "$BUILD_DIR"/*) fail "TMPDIR ($SCRATCH) must be outside the source and build trees" ;;
esac
cd "$SCRATCH"

# install_prefix: cmake --install the build into $PREFIX.
install_prefix() {
    expect_exit 0 cmake --install "$BUILD_DIR" --prefix "$PREFIX"
}

# help_of [SUBCOMMAND]: what the installed bench_mpi prints for --help.
help_of() {
    "$PREFIX/bin/bench_mpi" "$@" --help
}

# subcommands: the names `bench_mpi --help` lists under "Subcommands:".
subcommands() {
    help_of | awk '/^Subcommands:$/ { listing = 1; next } /^$/ { listing = 0 } listing { print $1 }'
}

# expect_only_entry_point_exported LIBRARY: the plugin's own symbols are hidden but the entry
# point (libstdc++'s headers declare theirs visible, which no flag changes).
expect_only_entry_point_exported() {
    local exported entry
    exported=$(nm -D --defined-only "$1" | c++filt | awk '{ $1 = ""; $2 = ""; print }' |
        grep -v -e '^ *bench_mpi_plugin_planners$' -e '^ *bench_mpi_plugin_ompl_version$' \
            -e 'std::' || true)
    [ -z "$exported" ] || fail "$1 exports more than its entry points: $exported"
    for entry in bench_mpi_plugin_planners bench_mpi_plugin_ompl_version; do
        nm -D --defined-only "$1" | grep " T $entry\$" >/dev/null || fail "$1 does not export $entry"
    done
}

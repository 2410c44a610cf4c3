#!/usr/bin/env bash
# The installed bash completion completes the commands --help lists, each command's options,
# --order's values, and .cfg and .db files where a job or a database goes.
source "$(dirname "$0")/lib.sh"
install_prefix
# shellcheck disable=SC1091
source "$PREFIX/share/bash-completion/completions/bench_mpi"

mkdir -p files/folder && touch files/a.cfg files/b.db files/c.log files/d.txt
# completes WORD...: COMPREPLY for the command line "bench_mpi WORD...", the last word being
# the one under the cursor, one per line, sorted.
completes() {
    COMP_WORDS=(bench_mpi "$@")
    COMP_CWORD=$#
    COMPREPLY=()
    _bench_mpi
    printf '%s\n' "${COMPREPLY[@]}" | sort
}
expect_completion() {
    local want=$1
    shift
    local got
    got=$(completes "$@")
    [ "$got" = "$(printf '%b' "$want" | sort)" ] || fail "bench_mpi $* <TAB>: got [$got], want [$(printf '%b' "$want")]"
}

got=$(completes "")
while read -r command; do
    grep -qx "$command" <<<"$got" || fail "bench_mpi <TAB> does not offer $command"
done < <(subcommands)
expect_completion 'files/a.cfg\nfiles/folder' files/
expect_completion '--order\n--out' --o
expect_completion 'ompl\nroundrobin' --order ""
expect_completion 'ompl\nroundrobin' --order = ""
expect_completion 'ompl' --order o
expect_completion '--path' check --pa
expect_completion 'files/a.cfg\nfiles/folder' check files/
expect_completion 'files/b.db\nfiles/folder' merge files/
expect_completion 'files/b.db\nfiles/c.log\nfiles/folder' import files/
expect_completion 'files/folder' --plugin files/
# Every subcommand that takes a job or a database (DB, X.db) completes its files.
while read -r command; do
    positionals=$(help_of "$command" | awk '/^Positionals:$/ { p = 1; next } /^$/ { p = 0 } p { print $1 }')
    got=$(completes "$command" files/)
    if grep -qxE 'DB|.*\.db' <<<"$positionals"; then
        grep -qx files/b.db <<<"$got" || fail "bench_mpi $command files/<TAB> does not offer files/b.db"
    fi
    if grep -qx '.*\.cfg' <<<"$positionals"; then
        grep -qx files/a.cfg <<<"$got" || fail "bench_mpi $command files/<TAB> does not offer files/a.cfg"
    fi
done < <(subcommands)
echo "bash completion: commands, options, values, .cfg and .db files"

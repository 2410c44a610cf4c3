#!/usr/bin/env bash
# The installed man page renders without a warning (man -l) and holds what the installed
# program's --help lists: every command, every option of each, the exit statuses, and every
# [benchmark] key the program accepts beyond OMPL.app's.
source "$(dirname "$0")/lib.sh"
install_prefix

page=$SCRATCH/page
LC_ALL=C MANWIDTH=250 MANPAGER=cat man --warnings -l "$PREFIX/share/man/man1/bench_mpi.1" \
    >"$page" 2>"$SCRATCH/warnings" || fail "man -l failed: $(cat "$SCRATCH/warnings")"
[ ! -s "$SCRATCH/warnings" ] || fail "man -l warns: $(cat "$SCRATCH/warnings")"

# section NAME: the lines of the rendered page's section NAME.
section() {
    awk -v name="$1" '/^[A-Z]/ { inside = ($0 == name); next } inside' "$page"
}
expect_in_page() {
    grep -qF -- "$1" "$page" || fail "the man page lacks '$1' ($2)"
}

grep -q "^BENCH_MPI(1)" "$page" || fail "no BENCH_MPI(1) header"
version=$("$PREFIX/bin/bench_mpi" --version | awk '{ print $2 }')
tail -n 1 "$page" | grep -F "bench_mpi $version" >/dev/null || fail "the page is not of bench_mpi $version"

commands=("")
while read -r command; do commands+=("$command"); done < <(subcommands)
[ ${#commands[@]} -ge 4 ] || fail "--help lists fewer than check, import and merge"
for command in "${commands[@]}"; do
    # shellcheck disable=SC2086
    help=$(help_of $command)
    [ -z "$command" ] || section COMMANDS | grep "^   bench_mpi $command$" >/dev/null ||
        fail "no 'bench_mpi $command' in COMMANDS"
    while read -r option; do
        expect_in_page "$option" "an option of 'bench_mpi $command'"
    done < <(grep -oE -- '(^|[ ,])--?[a-z][a-z-]*' <<<"$help" | tr -d ' ,' | sort -u)
    grep -q "^Exit status: " <<<"$help" || fail "'bench_mpi $command --help' has no exit status"
done

# The exit statuses, each with its meaning, as --help gives them.
statuses=$(help_of | sed -n '/^Exit status: /,$p' | tr '\n' ' ' | grep -oE '(: |; )[0-9]+ ' | tr -dc '0-9\n ')
for status in $statuses; do
    section "EXIT STATUS" | grep -E "^ +$status( |$)" >/dev/null || fail "EXIT STATUS lacks status $status"
done

# The [benchmark] keys, as the program's own error message lists them, but OMPL.app 1.5.2's.
printf '[benchmark]\nnot_a_key = 1\n' >"$SCRATCH/keys.cfg"
expect_exit 2 "$PREFIX/bin/bench_mpi" --dry-run "$SCRATCH/keys.cfg"
known=$(sed -n 's/.*known keys: //p' "$SCRATCH/out" | tr -d ',')
[ -n "$known" ] || fail "no list of known keys in: $(cat "$SCRATCH/out")"
added=0
for key in $known; do
    case $key in time_limit | mem_limit | run_count | output | save_paths | simplify) continue ;; esac
    section "JOB KEYS" | grep -E "^ +$key( |$)" >/dev/null || fail "JOB KEYS lacks the [benchmark] key $key"
    added=$((added + 1))
done
[ "$added" -gt 0 ] || fail "no key beyond OMPL.app's among: $known"
echo "man page: ${#commands[@]} commands, $added [benchmark] keys, no warning"

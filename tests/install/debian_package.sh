#!/usr/bin/env bash
# cpack makes bench-mpi_<version>_amd64.deb and a tarball for a prefix. The .deb depends on the
# Debian packages that hold the libraries bench_mpi links (dpkg -S finds them) and on
# openmpi-bin. In a throwaway system (a container, as root) it is installed with apt and its
# bench_mpi runs; BENCH_MPI_TEST_SYSTEM_INSTALL=1 or 0 says yes or no whatever the machine.
source "$(dirname "$0")/lib.sh"
command -v dpkg-deb >/dev/null || skip "no dpkg-deb: not a Debian system"

version=$("$BENCH_MPI" --version | awk '{ print $2 }')
expect_exit 0 cpack --config "$BUILD_DIR/CPackConfig.cmake" -B "$SCRATCH/packages" -G "DEB;TGZ"
deb=$SCRATCH/packages/bench-mpi_${version}_amd64.deb
tarball=$SCRATCH/packages/bench-mpi-$version-Linux.tar.gz
[ -f "$deb" ] || fail "no $deb: $(ls "$SCRATCH/packages")"
[ -f "$tarball" ] || fail "no $tarball: $(ls "$SCRATCH/packages")"

expect_exit 0 dpkg-deb --info "$deb"
info=$(cat "$SCRATCH/out")
for field in "Package: bench-mpi" "Version: $version" "Architecture: amd64"; do
    grep -qF " $field" <<<"$info" || fail "dpkg-deb --info lacks '$field': $info"
done
depends=$(sed -n 's/^ Depends: //p' <<<"$info" | tr ',' '\n' | sed 's/^ *//; s/ .*//')
expect_dependency() {
    grep -qx -- "$1" <<<"$depends" || fail "Depends lacks $1 ($2): $(tr '\n' ' ' <<<"$depends")"
}
# The package of each library the program links, as dpkg -S names it.
listing=$SCRATCH/packages/files
dpkg-deb --contents "$deb" >"$listing"
mkdir -p "$SCRATCH/unpacked" && dpkg-deb --extract "$deb" "$SCRATCH/unpacked"
program=$SCRATCH/unpacked/usr/bin/bench_mpi
[ -x "$program" ] || fail "no usr/bin/bench_mpi in the .deb"
# owner_of PATH: the package holding the file (dpkg may know it by its path before Debian's
# merged /usr, /lib/... for /usr/lib/...).
owner_of() {
    local real candidate
    real=$(readlink -f "$1")
    for candidate in "$1" "$real" "${real#/usr}"; do
        dpkg -S "$candidate" 2>/dev/null | head -n 1 | cut -d: -f1 && return
    done
    return 1
}
# An OMPL built from its sources into a prefix (docs/install.md) is in no Debian package: the
# .deb cannot depend on it, and needs that OMPL at the same path where it is installed.
ompl_unpackaged=""
owners=""
while read -r library; do
    # The dynamic loader is listed by its path alone (`/lib64/ld-linux-x86-64.so.2 (0x...)`).
    path=$(ldd "$program" | awk -v name="$library" '
        $1 == name { print $3 } $2 != "=>" && $1 ~ ("/" name "$") { print $1 }')
    [ -n "$path" ] || fail "ldd does not resolve $library"
    if ! owner=$(owner_of "$path"); then
        [[ $library == libompl.so* ]] || fail "dpkg -S knows no package of $path"
        ompl_unpackaged=$path
        continue
    fi
    expect_dependency "$owner" "holds $library"
    owners+="$owner "
done < <(readelf -d "$program" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
families=(libfcl libassimp libopenmpi libsqlite3 libboost-serialization)
if [ -z "$ompl_unpackaged" ]; then
    families+=(libompl)
else
    ! grep -q '^libompl' <<<"$depends" || fail "Depends names a Debian OMPL, but $ompl_unpackaged runs"
    echo "$ompl_unpackaged is in no Debian package: the .deb depends on no OMPL"
fi
for family in "${families[@]}"; do
    grep -q "\b$family" <<<"$owners" || fail "no package of $family among those of the linked libraries: $owners"
done
expect_dependency openmpi-bin "mpirun"
for file in ./usr/bin/bench_mpi ./usr/share/man/man1/bench_mpi.1 ./usr/include/bench_mpi/plugin.hpp \
    ./usr/share/bench_mpi/jobs/quick2d.cfg ./usr/share/bash-completion/completions/bench_mpi; do
    grep -q " $file$" "$listing" || fail "the .deb lacks $file"
done
tar -tzf "$tarball" | grep "^bench-mpi-$version-Linux/bin/bench_mpi$" >/dev/null || fail "the tarball lacks bin/bench_mpi"
echo "bench-mpi_${version}_amd64.deb depends on: $(tr '\n' ' ' <<<"$depends")"

throwaway_system() {
    case ${BENCH_MPI_TEST_SYSTEM_INSTALL:-} in
    1) return 0 ;;
    0) return 1 ;;
    esac
    [ "$(id -u)" -eq 0 ] || return 1
    [ -f /.dockerenv ] || [ -f /run/.containerenv ] || systemd-detect-virt --container --quiet 2>/dev/null
}
throwaway_system || skip "the .deb is not installed: not root in a container (BENCH_MPI_TEST_SYSTEM_INSTALL=1 forces it)"
if dpkg-query -W -f='${Status}' bench-mpi 2>/dev/null | grep "install ok installed" >/dev/null; then
    skip "bench-mpi is installed on this system already; it is left as it is"
fi
[ ! -e /usr/bin/bench_mpi ] || skip "/usr/bin/bench_mpi exists already; it is left as it is"
trap 'dpkg --purge bench-mpi >/dev/null 2>&1 || true; rm -rf "$SCRATCH"' EXIT
expect_exit 0 env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$deb"
expect_exit 0 /usr/bin/bench_mpi --version
expect_output "bench_mpi $version"
expect_exit 0 /usr/bin/bench_mpi --dry-run /usr/share/bench_mpi/jobs/quick2d.cfg
# Plugin authors find the package where pkg-config looks by itself (the file alone where OMPL's
# ompl.pc is not where pkg-config looks).
only_file=()
[ -z "$ompl_unpackaged" ] || only_file=(--maximum-traverse-depth=1)
[ "$(env -u PKG_CONFIG_PATH pkg-config "${only_file[@]}" --modversion bench_mpi)" = "$version" ] ||
    fail "pkg-config does not find bench_mpi.pc of the installed .deb"
echo "installed with apt: /usr/bin/bench_mpi --version says bench_mpi $version"

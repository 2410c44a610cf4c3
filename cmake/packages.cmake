# cpack: bench-mpi_<version>_amd64.deb for Debian 12 (apt install ./bench-mpi_*.deb brings every
# library it needs) and bench-mpi-<version>-Linux.tar.gz for a prefix; the files of
# cmake/install.cmake in both.
set(CPACK_GENERATOR DEB TGZ)
set(CPACK_PACKAGE_NAME bench-mpi)
set(CPACK_PACKAGE_VENDOR bench_mpi)
set(CPACK_PACKAGE_CONTACT "bench_mpi maintainers <bench_mpi@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Benchmarks OMPL motion planners on a cluster (MPI)")
set(CPACK_PACKAGE_DESCRIPTION "Runs OMPL.app benchmark jobs across MPI ranks, each run in a \
sandboxed process under hard time and memory limits, and writes OMPL's log format and benchmark \
database.")
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# dpkg-shlibdeps names the packages of the libraries the program links (libompl16, libfcl0.7,
# libassimp5, libopenmpi3, libsqlite3-0, libboost-serialization1.74.0, libc6, ...); mpirun is
# in no library.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS openmpi-bin)
# Building a plugin needs OMPL's headers; reading results, sqlite3 and OMPL's own scripts.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libompl-dev, pkg-config, sqlite3, ompl-demos")

include(CPack)

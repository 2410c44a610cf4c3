# bench_mpi as installed (docs/install.md): each test installs this build into a prefix of its
# own under $TMPDIR (or packs it with cpack) and uses it from there. Labelled "install".
# The pkg-config tests find an OMPL of a prefix (-DCMAKE_PREFIX_PATH) as its users do, through
# PKG_CONFIG_PATH: OMPL's package is PREFIX/share/ompl/cmake, its ompl.pc PREFIX/lib/pkgconfig.
get_filename_component(BENCH_MPI_OMPL_PREFIX "${ompl_DIR}/../../.." ABSOLUTE)
function(bench_mpi_install_test name)
    add_test(NAME install.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh)
    set_tests_properties(install.${name} PROPERTIES LABELS install SKIP_RETURN_CODE 77
        ENVIRONMENT "${BENCH_MPI_TEST_ENV};BENCH_MPI_BUILD_DIR=${PROJECT_BINARY_DIR};BENCH_MPI_OMPL_PKG_CONFIG_DIR=${BENCH_MPI_OMPL_PREFIX}/lib/pkgconfig")
endfunction()

bench_mpi_install_test(installed_job)
bench_mpi_install_test(plugin_find_package)
bench_mpi_install_test(plugin_pkg_config)
bench_mpi_install_test(man_page)
bench_mpi_install_test(bash_completion)
bench_mpi_install_test(debian_package)

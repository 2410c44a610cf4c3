# bench_mpi as installed (docs/install.md): each test installs this build into a prefix of its
# own under $TMPDIR (or packs it with cpack) and uses it from there. Labelled "install".
function(bench_mpi_install_test name)
    add_test(NAME install.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh)
    set_tests_properties(install.${name} PROPERTIES LABELS install SKIP_RETURN_CODE 77
        ENVIRONMENT "${BENCH_MPI_TEST_ENV};BENCH_MPI_BUILD_DIR=${PROJECT_BINARY_DIR}")
endfunction()

bench_mpi_install_test(installed_job)
bench_mpi_install_test(plugin_find_package)
bench_mpi_install_test(plugin_pkg_config)
bench_mpi_install_test(man_page)
bench_mpi_install_test(bash_completion)
bench_mpi_install_test(debian_package)

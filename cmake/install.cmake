# cmake --install BUILD --prefix PREFIX: bench_mpi as a tool (docs/install.md). Everything it
# installs is found from PREFIX alone: the sandbox helper is the installed program itself
# (/proc/self/exe), jobs name their meshes relative to themselves.
set(BENCH_MPI_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/bench_mpi)
set(BENCH_MPI_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/bench_mpi)

install(TARGETS bench_mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The man page and the bash completion, from the program's own --help (and the [benchmark] keys
# of docs/jobs.md), so that neither can drift from it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(BENCH_MPI_MAN_PAGE ${PROJECT_BINARY_DIR}/bench_mpi.1)
set(BENCH_MPI_COMPLETION ${PROJECT_BINARY_DIR}/bench_mpi.bash-completion)
add_custom_command(
    OUTPUT ${BENCH_MPI_MAN_PAGE} ${BENCH_MPI_COMPLETION}
    # A sanitizer build's program runs too; what it leaks at exit is no reason to fail.
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
            ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/help_pages.py
            --program $<TARGET_FILE:bench_mpi> --job-keys ${PROJECT_SOURCE_DIR}/docs/jobs.md
            --man ${BENCH_MPI_MAN_PAGE} --bash-completion ${BENCH_MPI_COMPLETION}
    DEPENDS bench_mpi ${PROJECT_SOURCE_DIR}/cmake/help_pages.py ${PROJECT_SOURCE_DIR}/docs/jobs.md
    COMMENT "Writing bench_mpi.1 and its bash completion from bench_mpi --help")
add_custom_target(bench_mpi_help_pages ALL DEPENDS ${BENCH_MPI_MAN_PAGE} ${BENCH_MPI_COMPLETION})
install(FILES ${BENCH_MPI_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${BENCH_MPI_COMPLETION} RENAME bench_mpi
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

# The shipped jobs with their meshes and the example plugin's sources, the batch scripts, the docs.
file(GLOB BENCH_MPI_SHIPPED_JOBS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/jobs/*.cfg)
install(FILES ${BENCH_MPI_SHIPPED_JOBS} DESTINATION ${BENCH_MPI_SHARE_DIR}/jobs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/jobs/meshes ${PROJECT_SOURCE_DIR}/jobs/plugin
        DESTINATION ${BENCH_MPI_SHARE_DIR}/jobs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cluster/ DESTINATION ${BENCH_MPI_SHARE_DIR}/cluster
        USE_SOURCE_PERMISSIONS)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR})

# For plugin authors: the one header, the CMake package and the pkg-config file.
install(FILES ${PROJECT_SOURCE_DIR}/include/bench_mpi/plugin.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bench_mpi)

file(STRINGS ${PROJECT_SOURCE_DIR}/include/bench_mpi/plugin.hpp BENCH_MPI_PLUGIN_API_LINE
     REGEX "kPluginApiVersion = [0-9]+")
string(REGEX REPLACE ".*kPluginApiVersion = ([0-9]+).*" "\\1" BENCH_MPI_PLUGIN_API_VERSION
       "${BENCH_MPI_PLUGIN_API_LINE}")
if(NOT BENCH_MPI_PLUGIN_API_VERSION MATCHES "^[0-9]+$")
    message(FATAL_ERROR "no 'kPluginApiVersion = N' in include/bench_mpi/plugin.hpp")
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bench_mpiConfig.cmake.in
    ${PROJECT_BINARY_DIR}/package/bench_mpiConfig.cmake
    INSTALL_DESTINATION ${BENCH_MPI_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
# Any 0.x from the version asked for: a plugin that does not fit is refused by its API version.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/bench_mpiConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/bench_mpiConfig.cmake
              ${PROJECT_BINARY_DIR}/package/bench_mpiConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/bench_mpi_add_plugin.cmake
        DESTINATION ${BENCH_MPI_CMAKE_DIR})

# The .pc file finds the prefix from where it lies, as the CMake package does.
file(RELATIVE_PATH BENCH_MPI_PC_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" BENCH_MPI_PC_PREFIX "${BENCH_MPI_PC_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/bench_mpi.pc.in ${PROJECT_BINARY_DIR}/package/bench_mpi.pc
               @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/bench_mpi.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

cmake_minimum_required(VERSION 3.22)
project(bench_mpi VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(BENCH_MPI_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(BENCH_MPI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BENCH_MPI_ODR_CHECK
       "Build bench_mpi_odr_check: a name two modules define differently fails the build (CI)" OFF)
option(BUILD_TESTING "Build the tests" ON)
include(GNUInstallDirs)

# Every dependency comes from Debian 12's packages (see cluster/install-debian-deps.sh), but
# OMPL may be any release from 1.5.2 to 2.0.x: -DCMAKE_PREFIX_PATH=PREFIX picks one installed in
# PREFIX over Debian's (docs/install.md). No version in find_package: OMPL 2's package answers
# only requests for 2.x.
find_package(ompl REQUIRED)
if(OMPL_VERSION VERSION_LESS 1.5.2)
    message(FATAL_ERROR "bench_mpi needs OMPL 1.5.2 or later, and ${ompl_DIR} is OMPL ${OMPL_VERSION}")
elseif(OMPL_VERSION VERSION_GREATER_EQUAL 2.1)
    message(WARNING "OMPL ${OMPL_VERSION} (${ompl_DIR}) is later than any bench_mpi was tested "
                    "against (1.5.2 to 2.0.2)")
endif()
message(STATUS "OMPL ${OMPL_VERSION}: ${ompl_DIR}")
# VAMP (docs/robots.md#vamp), the collision checker OMPL 2 builds with --with-vamp: its headers
# beside OMPL's (PREFIX/include/ompl-2.0/vamp) or in a prefix of CMAKE_PREFIX_PATH. Its installed
# CMake package (share/cmake/vamp) cannot be loaded (it calls find_dependency without including
# it, and names targets it does not define), so the headers are found directly. AUTO: with VAMP
# where found (never against OMPL 1.x); ON: an error where not; OFF: without.
set(BENCH_MPI_VAMP AUTO CACHE STRING "Build robot problems' VAMP checker: AUTO, ON or OFF")
set_property(CACHE BENCH_MPI_VAMP PROPERTY STRINGS AUTO ON OFF)
set(BENCH_MPI_VAMP_FLAGS "-march=native" CACHE STRING
    "The compiler flags of the one file that includes VAMP (it needs AVX2: -mavx2 -mfma -mbmi2 for a portable build)")
set(BENCH_MPI_WITH_VAMP OFF)
if(NOT BENCH_MPI_VAMP STREQUAL "OFF")
    find_path(BENCH_MPI_VAMP_INCLUDE_DIR vamp/robots/panda.hh
              HINTS ${OMPL_INCLUDE_DIRS} PATH_SUFFIXES ompl-2.0 include/ompl-2.0)
    # VAMP's headers include pdqsort.h, which VAMP's install leaves out (build-ompl.sh adds it).
    find_path(BENCH_MPI_PDQSORT_INCLUDE_DIR pdqsort.h HINTS ${BENCH_MPI_VAMP_INCLUDE_DIR}/vamp)
    if(BENCH_MPI_VAMP_INCLUDE_DIR AND NOT BENCH_MPI_PDQSORT_INCLUDE_DIR)
        message(WARNING "VAMP (${BENCH_MPI_VAMP_INCLUDE_DIR}/vamp) lacks pdqsort.h, which its "
                        "headers include: install OMPL with cluster/build-ompl.sh --with-vamp, or "
                        "give -DBENCH_MPI_PDQSORT_INCLUDE_DIR=the folder of pdqsort.h")
    endif()
    if(BENCH_MPI_VAMP_INCLUDE_DIR AND BENCH_MPI_PDQSORT_INCLUDE_DIR)
        set(BENCH_MPI_WITH_VAMP ON)
        message(STATUS "VAMP: ${BENCH_MPI_VAMP_INCLUDE_DIR}/vamp (collision_checker = vamp)")
    elseif(BENCH_MPI_VAMP STREQUAL "ON")
        message(FATAL_ERROR "BENCH_MPI_VAMP=ON, but no VAMP headers (vamp/robots/panda.hh) beside "
                            "OMPL's (${OMPL_INCLUDE_DIRS}) nor in CMAKE_PREFIX_PATH: build OMPL 2 "
                            "with cluster/build-ompl.sh --with-vamp (docs/install.md)")
    else()
        message(STATUS "VAMP: not found (collision_checker = vamp is an error)")
    endif()
endif()
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(SQLite3 REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# Robots (docs/robots.md): URDF, SRDF, MoveIt's YAML, forward kinematics.
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)

# omplConfig.cmake only sets variables; wrap them in a target. SYSTEM keeps OMPL's own
# warnings out of -Werror builds.
add_library(bench_mpi_ompl INTERFACE)
target_include_directories(bench_mpi_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(bench_mpi_ompl INTERFACE ${OMPL_LIBRARIES} Eigen3::Eigen Threads::Threads)
# libompl first among a program's shared libraries, so that the dynamic linker binds OMPL's
# calls to OMPL's own Eigen code: FCL and orocos-kdl export Eigen template code built against
# another Eigen, and BIT*'s informed sampler crashed on orocos-kdl's (docs/robots.md, "Inside").
# Link options come before the objects and libraries on the link line.
list(GET OMPL_LIBRARIES 0 BENCH_MPI_OMPL_LIBRARY)
if(TARGET ${BENCH_MPI_OMPL_LIBRARY})
    set(BENCH_MPI_OMPL_LIBRARY "$<TARGET_LINKER_FILE:${BENCH_MPI_OMPL_LIBRARY}>")
endif()
target_link_options(bench_mpi_ompl INTERFACE
    "LINKER:--push-state,--no-as-needed" "${BENCH_MPI_OMPL_LIBRARY}" "LINKER:--pop-state")

# The version a run records (experiments.version) and a plugin must match, and its
# OMPL_VERSION_VALUE, which the planners check against ompl/config.h.
set(BENCH_MPI_OMPL_VERSION "${OMPL_VERSION}")
string(REGEX MATCH "^([0-9]+)\\.([0-9]+)\\.([0-9]+)" BENCH_MPI_OMPL_VERSION_MATCH "${OMPL_VERSION}")
math(EXPR BENCH_MPI_OMPL_VERSION_VALUE
     "${CMAKE_MATCH_1} * 1000000 + ${CMAKE_MATCH_2} * 1000 + ${CMAKE_MATCH_3}")
# An installed bench_mpi finds the libompl of a prefix it was built against, as the build tree's
# does; one of the system's directories (Debian's) needs no run path. The directory is that of the
# library file: OMPL 2.0.2's OMPL_LIBRARY_DIRS says /usr/lib whatever its prefix (its package
# file's prefix is overwritten by Eigen's before it is used).
list(GET OMPL_LIBRARIES 0 BENCH_MPI_OMPL_LIBRARY_FILE)
if(TARGET ${BENCH_MPI_OMPL_LIBRARY_FILE})
    get_target_property(BENCH_MPI_OMPL_CONFIGS ${BENCH_MPI_OMPL_LIBRARY_FILE} IMPORTED_CONFIGURATIONS)
    list(GET BENCH_MPI_OMPL_CONFIGS 0 BENCH_MPI_OMPL_CONFIG)
    get_target_property(BENCH_MPI_OMPL_LIBRARY_FILE ${BENCH_MPI_OMPL_LIBRARY_FILE}
        IMPORTED_LOCATION_${BENCH_MPI_OMPL_CONFIG})
endif()
get_filename_component(BENCH_MPI_OMPL_LIBRARY_DIR "${BENCH_MPI_OMPL_LIBRARY_FILE}" DIRECTORY)
if(NOT BENCH_MPI_OMPL_LIBRARY_DIR IN_LIST CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES)
    set(CMAKE_INSTALL_RPATH "${BENCH_MPI_OMPL_LIBRARY_DIR}")
endif()

# What a planner plugin builds with: the header and OMPL. An installed bench_mpi gives plugin
# authors the same as an imported target (cmake/bench_mpiConfig.cmake.in).
add_library(bench_mpi_plugin INTERFACE)
target_include_directories(bench_mpi_plugin INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bench_mpi_plugin INTERFACE bench_mpi_ompl)
add_library(bench_mpi::plugin ALIAS bench_mpi_plugin)
include(cmake/bench_mpi_add_plugin.cmake)

add_library(bench_mpi_warnings INTERFACE)
target_compile_options(bench_mpi_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(BENCH_MPI_WERROR)
    target_compile_options(bench_mpi_warnings INTERFACE -Werror)
endif()
if(BENCH_MPI_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(jobs)
# The example plugin is built as its authors' would be, and held to the project's warnings.
target_link_libraries(straight_line_planner PRIVATE bench_mpi_warnings)

include(cmake/install.cmake)
include(cmake/packages.cmake)

if(BUILD_TESTING)
    enable_testing()
    add_subdirectory(tests)
endif()

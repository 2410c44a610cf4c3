find_package(GTest REQUIRED)
include(GoogleTest)

# OMPL.app's benchmark problems, from the workplace's shared folder. Tests that need them skip
# (GTEST_SKIP) when the folder is absent.
set(BENCH_MPI_OMPLAPP_PROBLEMS "${PROJECT_SOURCE_DIR}/../shared/problems/omplapp-1.5.2"
    CACHE PATH "OMPL.app 1.5.2 resources (2D/ and 3D/); tests skip when absent")

# MotionBenchMaker's Panda problems (docs/robots.md), from the same shared folder; and, for an
# optional test of every robot of VAMP's MotionBenchMaker sets, a folder of them
# ({panda,ur5,fetch,baxter}/), empty by default.
set(BENCH_MPI_MBM_PANDA "${PROJECT_SOURCE_DIR}/../shared/problems/mbm-panda"
    CACHE PATH "MotionBenchMaker's Panda (panda.urdf, problems/); tests skip when absent")
set(BENCH_MPI_ROBOT_SETS "" CACHE PATH
    "MotionBenchMaker sets of several robots (panda/, ur5/, fetch/, baxter/); a test checks every problem when given")

# For the integration scripts; the GoogleTest programs get the folders compiled in (the
# environment variables of the same names override them).
set(BENCH_MPI_TEST_ENV
    "BENCH_MPI_OMPLAPP_PROBLEMS=${BENCH_MPI_OMPLAPP_PROBLEMS}"
    "BENCH_MPI_MBM_PANDA=${BENCH_MPI_MBM_PANDA}"
    "BENCH_MPI_ROBOT_SETS=${BENCH_MPI_ROBOT_SETS}"
    "BENCH_MPI_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "BENCH_MPI_WITH_VAMP=${BENCH_MPI_WITH_VAMP}"
    "BENCH_MPI_BINARY=$<TARGET_FILE:bench_mpi>"
    "OMPL_ROUNDTRIP_CHECK=$<TARGET_FILE:ompl_roundtrip_check>"
    "FAULT_PLUGIN=$<TARGET_FILE:bench_mpi_fault_planners>")

add_library(bench_mpi_test_support STATIC support/test_support.cpp)
target_include_directories(bench_mpi_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(bench_mpi_test_support PUBLIC GTest::gtest bench_mpi_warnings)
target_compile_definitions(bench_mpi_test_support PRIVATE
    BENCH_MPI_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}"
    BENCH_MPI_OMPLAPP_PROBLEMS_DEFAULT="${BENCH_MPI_OMPLAPP_PROBLEMS}"
    BENCH_MPI_MBM_PANDA_DEFAULT="${BENCH_MPI_MBM_PANDA}")

# Reads a result database without the code under test.
add_library(bench_mpi_test_database STATIC support/database_query.cpp)
target_link_libraries(bench_mpi_test_database PUBLIC bench_mpi_test_support PRIVATE SQLite::SQLite3)

add_library(bench_mpi_test_problems STATIC support/easy_problems.cpp)
target_link_libraries(bench_mpi_test_problems PUBLIC bench_mpi_test_support bench_mpi_config)

# What the tests of the store and of what writes and reads its databases (ompl_log, merge,
# study) share: their databases read on a connection of their own, and the two outside
# programs that check logs (OMPL's ompl_benchmark_statistics, our ompl_roundtrip_check).
add_library(bench_mpi_test_store STATIC support/store_test_tools.cpp)
target_link_libraries(bench_mpi_test_store PUBLIC bench_mpi_test_support bench_mpi_results
    PRIVATE SQLite::SQLite3)
target_compile_definitions(bench_mpi_test_store PRIVATE
    BENCH_MPI_ROUNDTRIP_CHECK="$<TARGET_FILE:ompl_roundtrip_check>"
    BENCH_MPI_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
add_dependencies(bench_mpi_test_store ompl_roundtrip_check)

# Every unit test program, with what its tests use: all the sanitizer build builds
# (tests/run.sh), so that it compiles none of what only the other tests use (the benchmark
# programs, the man page).
add_custom_target(bench_mpi_unit_tests)

# One test program per module: tests/unit/<module>/*.cpp, labelled "unit" (the sanitizer
# build runs exactly these). SERIAL: its tests time things and run alone.
function(bench_mpi_unit_test module)
    cmake_parse_arguments(T "SERIAL" "" "PROPERTIES" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${module}/*.cpp)
    if(NOT sources)
        return()
    endif()
    if(BENCH_MPI_SANITIZE)
        # In each program itself: the sanitizer runtimes look these functions up by name.
        list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/sanitizer_defaults.cpp)
    endif()
    add_executable(${module}_test ${sources})
    if(BENCH_MPI_SANITIZE)
        target_compile_definitions(${module}_test PRIVATE BENCH_MPI_SANITIZED_BUILD)
    endif()
    target_link_libraries(${module}_test PRIVATE bench_mpi_${module} bench_mpi_test_support
        GTest::gtest_main bench_mpi_warnings ${T_UNPARSED_ARGUMENTS})
    add_dependencies(bench_mpi_unit_tests ${module}_test)
    gtest_discover_tests(${module}_test TEST_PREFIX "${module}."
        PROPERTIES LABELS unit RUN_SERIAL ${T_SERIAL} ${T_PROPERTIES}
        DISCOVERY_TIMEOUT 60)
endfunction()

bench_mpi_unit_test(records)
bench_mpi_unit_test(sqlite)
bench_mpi_unit_test(wire)
# The statistics' oracle: Debian's python3-scipy (not a python3 that PATH may find first)
# writes its cases once for all the statistics tests.
set(BENCH_MPI_SCIPY_CASES_FILE ${CMAKE_CURRENT_BINARY_DIR}/statistics_scipy_cases.tsv)
add_test(NAME statistics.scipy_cases COMMAND /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/unit/statistics/scipy_cases.py ${BENCH_MPI_SCIPY_CASES_FILE})
set_tests_properties(statistics.scipy_cases PROPERTIES LABELS unit
    FIXTURES_SETUP statistics_scipy_cases)
bench_mpi_unit_test(statistics PROPERTIES FIXTURES_REQUIRED statistics_scipy_cases)
target_compile_definitions(statistics_test PRIVATE
    BENCH_MPI_SCIPY_CASES_FILE="${BENCH_MPI_SCIPY_CASES_FILE}")
bench_mpi_unit_test(comparison)
bench_mpi_unit_test(config)
bench_mpi_unit_test(matrix)
bench_mpi_unit_test(geometry)
bench_mpi_unit_test(robot)
bench_mpi_unit_test(problem)
bench_mpi_unit_test(planners bench_mpi_problem bench_mpi_run bench_mpi_test_problems)
bench_mpi_unit_test(run SERIAL bench_mpi_test_problems)
bench_mpi_unit_test(results SQLite::SQLite3 bench_mpi_test_store)
bench_mpi_unit_test(ompl_log SQLite::SQLite3 bench_mpi_test_store)
bench_mpi_unit_test(merge SQLite::SQLite3 bench_mpi_ompl_log bench_mpi_test_store)
bench_mpi_unit_test(recorder bench_mpi_test_database)
# The sweeps' oracle: a database with sweeps and scipy's statistics of each swept value.
set(BENCH_MPI_SWEEP_CASES_DATABASE ${CMAKE_CURRENT_BINARY_DIR}/study_sweep_cases.db)
set(BENCH_MPI_SWEEP_CASES_EXPECTED ${CMAKE_CURRENT_BINARY_DIR}/study_sweep_cases.tsv)
add_test(NAME study.sweep_cases COMMAND /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/unit/study/sweep_cases.py ${BENCH_MPI_SWEEP_CASES_DATABASE}
    ${BENCH_MPI_SWEEP_CASES_EXPECTED})
set_tests_properties(study.sweep_cases PROPERTIES LABELS unit FIXTURES_SETUP study_sweep_cases)
# The study tests make their databases with the results, ompl_log and merge modules.
bench_mpi_unit_test(study bench_mpi_results bench_mpi_ompl_log bench_mpi_merge bench_mpi_statistics
    bench_mpi_test_store SQLite::SQLite3 PROPERTIES FIXTURES_REQUIRED study_sweep_cases)
if(TARGET study_test)
    target_compile_definitions(study_test PRIVATE
        BENCH_MPI_SWEEP_CASES_DATABASE="${BENCH_MPI_SWEEP_CASES_DATABASE}"
        BENCH_MPI_SWEEP_CASES_EXPECTED="${BENCH_MPI_SWEEP_CASES_EXPECTED}")
endif()
# The suites' oracle: a database of several problem sets and numpy's and scipy's suite views.
set(BENCH_MPI_SUITE_CASES_DATABASE ${CMAKE_CURRENT_BINARY_DIR}/suite_cases.db)
set(BENCH_MPI_SUITE_CASES_EXPECTED ${CMAKE_CURRENT_BINARY_DIR}/suite_cases.tsv)
add_test(NAME suite.suite_cases COMMAND /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/unit/suite/suite_cases.py ${BENCH_MPI_SUITE_CASES_DATABASE}
    ${BENCH_MPI_SUITE_CASES_EXPECTED})
set_tests_properties(suite.suite_cases PROPERTIES LABELS unit FIXTURES_SETUP suite_cases)
bench_mpi_unit_test(suite PROPERTIES FIXTURES_REQUIRED suite_cases)
target_compile_definitions(suite_test PRIVATE
    BENCH_MPI_SUITE_CASES_DATABASE="${BENCH_MPI_SUITE_CASES_DATABASE}"
    BENCH_MPI_SUITE_CASES_EXPECTED="${BENCH_MPI_SUITE_CASES_EXPECTED}")
# The robot tests' oracles (numpy, xml.etree): checked on hand-worked poses and, with the
# MotionBenchMaker Panda folder (BENCH_MPI_MBM_PANDA), on the Panda's Denavit-Hartenberg frames.
add_test(NAME robot_oracles.fk_selftest COMMAND /usr/bin/python3
    ${CMAKE_CURRENT_SOURCE_DIR}/support/urdf_fk_oracle_selftest.py ${BENCH_MPI_MBM_PANDA}/panda.urdf)
set_tests_properties(robot_oracles.fk_selftest PROPERTIES LABELS unit)
find_package(ZLIB REQUIRED)  # the report's tests unpack its data as the page does
bench_mpi_unit_test(report bench_mpi_sqlite ZLIB::ZLIB)
if(TARGET report_test)
    # The model and the JSON writer are the report module's own (src/report).
    target_include_directories(report_test PRIVATE ${PROJECT_SOURCE_DIR}/src/report)
    # The page's data contract (docs/report-data.md) against what the C++ writes and what
    # page.js reads.
    add_executable(report_data_cases unit/report/data_contract/report_data_cases.cpp
        unit/report/report_databases.cpp)
    target_link_libraries(report_data_cases PRIVATE bench_mpi_report bench_mpi_sqlite
        bench_mpi_warnings)
    target_include_directories(report_data_cases PRIVATE ${PROJECT_SOURCE_DIR}/src/report
        ${CMAKE_CURRENT_SOURCE_DIR}/unit/report)
    add_dependencies(bench_mpi_unit_tests report_data_cases)
    add_test(NAME report.data_contract
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/unit/report/data_contract/data_contract.sh
            $<TARGET_FILE:report_data_cases> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/report_data_contract)
    set_tests_properties(report.data_contract PROPERTIES LABELS unit)
endif()
bench_mpi_unit_test(mpi bench_mpi_wire)
if(TARGET mpi_test)
    target_include_directories(mpi_test PRIVATE ${PROJECT_SOURCE_DIR}/src/mpi)  # protocol.hpp
endif()
bench_mpi_unit_test(cli)
bench_mpi_unit_test(sandbox SERIAL bench_mpi_run bench_mpi_test_problems)
if(TARGET sandbox_test)
    target_include_directories(sandbox_test PRIVATE ${PROJECT_SOURCE_DIR}/src/sandbox)
    target_compile_definitions(sandbox_test PRIVATE
        BENCH_MPI_FAULT_PLUGIN="$<TARGET_FILE:bench_mpi_fault_planners>"
        BENCH_MPI_EXECUTABLE="$<TARGET_FILE:bench_mpi>")
    add_dependencies(sandbox_test bench_mpi_fault_planners bench_mpi)
endif()

# No module includes one above it (docs/code.md's order).
add_test(NAME module_order
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/module_order.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(module_order PROPERTIES LABELS unit)

add_subdirectory(fault_injection)
add_subdirectory(integration)
add_subdirectory(install)
add_subdirectory(perf)

# The checked-in .clang-format holds for every source file, the report page's script too.
file(GLOB_RECURSE BENCH_MPI_FORMATTED_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.hpp
    ${PROJECT_SOURCE_DIR}/src/*.js ${PROJECT_SOURCE_DIR}/include/*.hpp
    ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp
    ${PROJECT_SOURCE_DIR}/tests/*.js)
add_test(NAME format COMMAND clang-format --dry-run --Werror ${BENCH_MPI_FORMATTED_SOURCES})
set_tests_properties(format PROPERTIES LABELS format)
# The report page's script and the contract's checker, by Debian's eslint with the checked-in
# .eslintrc.json. NODE_PATH: Debian's node modules, where nodesource's node does not look; the
# unix formatter needs none of eslint's optional modules; eslint 6 reads paths relative to the
# folder it runs in.
file(GLOB_RECURSE BENCH_MPI_LINTED_SCRIPTS CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/src/*.js ${PROJECT_SOURCE_DIR}/tests/*.js)
add_test(NAME format.eslint
    COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs:/usr/lib/nodejs
        eslint --format unix --max-warnings 0 ${BENCH_MPI_LINTED_SCRIPTS}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(format.eslint PROPERTIES LABELS format)

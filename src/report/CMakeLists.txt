# The page (page.html, page.css, page.js) and plotly.js go into the binary at build time, so
# that `bench_mpi report` writes a whole page where none of these files exists. plotly.js
# (Debian's python3-plotly, MIT) is embedded gzipped and base64-encoded, as the page holds it
# and unpacks it (DecompressionStream): 1.9 MB instead of 8.6.
find_file(BENCH_MPI_PLOTLY_JS plotly.js PATHS /usr/share/python3-plotly NO_DEFAULT_PATH)
if(NOT BENCH_MPI_PLOTLY_JS)
    message(FATAL_ERROR "plotly.js not found: install Debian's python3-plotly "
                        "(cluster/install-debian-deps.sh) or set BENCH_MPI_PLOTLY_JS")
endif()
file(READ ${BENCH_MPI_PLOTLY_JS} plotly_head LIMIT 200)
string(REGEX MATCH "plotly\\.js v([0-9.]+)" plotly_version_text "${plotly_head}")
set(BENCH_MPI_PLOTLY_VERSION "${CMAKE_MATCH_1}")

set(generated ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp)
set(plotly_packed ${CMAKE_CURRENT_BINARY_DIR}/plotly.js.gz.b64)
add_custom_command(OUTPUT ${plotly_packed}
    COMMAND sh -c "gzip -9 -n -c \"$1\" | base64 -w 0 > \"$2\"" pack ${BENCH_MPI_PLOTLY_JS}
            ${plotly_packed}
    DEPENDS ${BENCH_MPI_PLOTLY_JS}
    COMMENT "Packing plotly.js for the report page"
    VERBATIM)
set(page_files page.html page.css page.js)
add_custom_command(OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${generated} -DPLOTLY=${plotly_packed}
            -DPLOTLY_VERSION=${BENCH_MPI_PLOTLY_VERSION} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
    DEPENDS ${plotly_packed} ${page_files} embed_page.cmake
    COMMENT "Embedding the report page"
    VERBATIM)

# zlib packs the page's data as plotly.js is packed (gzip, base64).
find_package(ZLIB REQUIRED)
bench_mpi_module(report SOURCES
    gzip_base64.cpp json_writer.cpp report_json.cpp report_model.cpp report_page.cpp
    suite_section.cpp summaries.cpp ${generated}
    DEPENDS bench_mpi_study bench_mpi_statistics bench_mpi_comparison bench_mpi_suite)
target_include_directories(bench_mpi_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_mpi_report PRIVATE ZLIB::ZLIB)
# plotly.js is one string of 2.6 MB; ISO C++ only promises 64 KB, GCC takes it.
set_source_files_properties(${generated} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)

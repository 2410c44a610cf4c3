# bench_mpi_add_plugin(<name> <source>...): a planner plugin, the library bench_mpi loads with
# `--plugin` or `[benchmark] plugin =` (see bench_mpi/plugin.hpp). It is built the way the loader
# needs: a module for dlopen, position-independent, every symbol hidden but the entry point that
# plugin.hpp exports, and no symbol left undefined (an error when it is linked, not when a job
# loads it). The plugin API version is the one of the plugin.hpp it compiles against, which
# bench_mpi checks when it loads the plugin.
function(bench_mpi_add_plugin name)
    if(NOT ARGN)
        message(FATAL_ERROR "bench_mpi_add_plugin(${name}): no source files given")
    endif()
    add_library(${name} MODULE ${ARGN})
    target_link_libraries(${name} PRIVATE bench_mpi::plugin)
    set_target_properties(${name} PROPERTIES
        POSITION_INDEPENDENT_CODE ON
        CXX_VISIBILITY_PRESET hidden
        VISIBILITY_INLINES_HIDDEN ON)
    target_link_options(${name} PRIVATE LINKER:--no-undefined)
endfunction()

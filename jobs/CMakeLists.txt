# The jobs are data; jobs/plugin holds an example planner plugin to build.
add_subdirectory(plugin)

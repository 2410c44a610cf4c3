bench_mpi_module(config SOURCES
    job_error.cpp
    cfg_text.cpp
    setting_list.cpp
    setting_values.cpp
    sweep.cpp
    experiment_parameters.cpp
    problem_section.cpp
    robot_section.cpp
    benchmark_section.cpp
    planner_section.cpp
    parse_job.cpp)

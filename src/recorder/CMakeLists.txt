bench_mpi_module(recorder SOURCES job_recorder.cpp
    DEPENDS bench_mpi_config bench_mpi_matrix bench_mpi_records bench_mpi_mpi bench_mpi_results
    bench_mpi_ompl_log)

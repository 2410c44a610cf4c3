bench_mpi_module(suite SOURCES suite_members.cpp suite_read.cpp suite_views.cpp DEPENDS
                     bench_mpi_study bench_mpi_comparison bench_mpi_statistics)

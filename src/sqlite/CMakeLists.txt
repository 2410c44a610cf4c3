bench_mpi_module(sqlite SOURCES sqlite.cpp DEPENDS SQLite::SQLite3)

bench_mpi_module(results SOURCES
    result_store.cpp
    store_tables.cpp
    run_rows.cpp
    writer_lock.cpp
    disk_reserve.cpp
    log_writer.cpp
    log_import.cpp
    insert_thread.cpp
    log_lines.cpp
    database_merge.cpp
    log_text.cpp
    property_column.cpp
    schema.cpp
    DEPENDS bench_mpi_records bench_mpi_sqlite)
target_link_libraries(bench_mpi_results PRIVATE SQLite::SQLite3 Threads::Threads)

bench_mpi_module(results SOURCES
    result_store.cpp
    store_tables.cpp
    run_rows.cpp
    writer_lock.cpp
    disk_reserve.cpp
    log_text.cpp
    stored_values.cpp
    property_column.cpp
    schema.cpp
    DEPENDS bench_mpi_records bench_mpi_sqlite)

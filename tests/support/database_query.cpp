#include "database_query.hpp"

#include <sqlite3.h>

namespace bench_mpi::test {

std::string query(const std::filesystem::path& database, const std::string& sql) {
    sqlite3* handle = nullptr;
    sqlite3_open(database.c_str(), &handle);
    std::string text;
    sqlite3_exec(
        handle, sql.c_str(),
        [](void* out, int columns, char** values, char**) {
            auto& result = *static_cast<std::string*>(out);
            for (int i = 0; i < columns; ++i)
                result +=
                    std::string(values[i] ? values[i] : "NULL") + (i + 1 < columns ? "|" : "\n");
            return 0;
        },
        &text, nullptr);
    sqlite3_close(handle);
    return text;
}

}  // namespace bench_mpi::test

// What a tool that reads a database needs of the sqlite module, and the two ways a statement
// runs again.

#include "bench_mpi/sqlite.hpp"

#include <gtest/gtest.h>

#include <string>

#include "test_support.hpp"

namespace bench_mpi {
namespace {

using sqlite::Database;
using sqlite::Statement;

std::filesystem::path makeDatabase(const test::ScratchDir& dir) {
    const auto file = dir.path() / "made.db";
    const auto database = Database::open(file, Database::Access::Create);
    sqlite::execute(database.handle(),
                    "CREATE TABLE runs (id INTEGER, time REAL, name TEXT);"
                    "INSERT INTO runs VALUES (1, 0.5, 'rrt'), (2, NULL, NULL)");
    return file;
}

TEST(SqliteDatabase, TablesAndTheirColumnsAsDeclared) {
    const test::ScratchDir dir;
    const auto database = Database::open(makeDatabase(dir), Database::Access::ReadOnly);
    EXPECT_TRUE(sqlite::hasTable(database.handle(), "runs"));
    EXPECT_FALSE(sqlite::hasTable(database.handle(), "progress"));
    const auto columns = sqlite::tableColumns(database.handle(), "runs");
    ASSERT_EQ(columns.size(), 3u);
    EXPECT_EQ(columns[1].name, "time");
    EXPECT_EQ(columns[1].declaredType, "REAL");
    EXPECT_TRUE(sqlite::tableColumns(database.handle(), "progress").empty());
}

TEST(SqliteDatabase, AReaderSeesColumnsByNameAndValueByType) {
    const test::ScratchDir dir;
    const auto database = Database::open(makeDatabase(dir), Database::Access::ReadOnly);
    Statement select(database.handle(), "SELECT id, time, name FROM runs ORDER BY id");
    ASSERT_EQ(select.columnCount(), 3);
    EXPECT_EQ(select.columnName(0), "id");
    EXPECT_EQ(select.columnName(2), "name");
    ASSERT_TRUE(select.step());
    EXPECT_EQ(select.columnInt(0), 1);
    EXPECT_EQ(select.columnDouble(1), 0.5);
    EXPECT_EQ(select.columnText(2), "rrt");
    EXPECT_FALSE(select.isNull(1));
    ASSERT_TRUE(select.step());
    EXPECT_TRUE(select.isNull(1));
    EXPECT_TRUE(select.isNull(2));
    EXPECT_EQ(select.columnText(2), "");
    EXPECT_FALSE(select.step());
}

TEST(SqliteDatabase, ReadOnlyRefusesAWriteNamingTheFile) {
    const test::ScratchDir dir;
    const auto file = makeDatabase(dir);
    const auto database = Database::open(file, Database::Access::ReadOnly);
    try {
        sqlite::execute(database.handle(), "DELETE FROM runs");
        FAIL() << "a read-only database was written";
    } catch (const StoreError& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

TEST(SqliteDatabase, AMissingFileIsNotCreatedByAReader) {
    const test::ScratchDir dir;
    const auto file = dir.path() / "missing.db";
    EXPECT_THROW(Database::open(file, Database::Access::ReadOnly), StoreError);
    EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(SqliteStatement, RestartKeepsTheParametersAndRestartUnboundDropsThem) {
    const auto database = Database::inMemory();
    Statement echo(database.handle(), "SELECT ?");
    echo.bind(1, std::int64_t{7});
    ASSERT_TRUE(echo.step());
    EXPECT_EQ(echo.restart().step() ? echo.columnInt(0) : -1, 7);
    ASSERT_TRUE(echo.restartUnbound().step());
    EXPECT_TRUE(echo.isNull(0));
}

TEST(SqliteQuotedIdentifier, DoublesInnerQuotes) {
    EXPECT_EQ(sqlite::quotedIdentifier("time"), "\"time\"");
    EXPECT_EQ(sqlite::quotedIdentifier("a\"b"), "\"a\"\"b\"");
}

}  // namespace
}  // namespace bench_mpi

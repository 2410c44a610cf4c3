// The report's own parts that a page depends on: the data's JSON is safe inside <script> and
// keeps every double exactly; the default page is next to the first database.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bench_mpi/report.hpp"
#include "json_writer.hpp"

namespace bench_mpi {
namespace {

TEST(JsonWriter, ObjectsArraysAndCommas) {
    report::JsonWriter json;
    json.beginObject().key("a").values({1, 2.5}).key("b").beginObject().endObject();
    json.key("c").value(std::uint64_t{3}).key("d").value(true).key("e").null().endObject();
    EXPECT_EQ(json.text(), R"({"a":[1,2.5],"b":{},"c":3,"d":true,"e":null})");
}

TEST(JsonWriter, TextCannotEndTheScriptElement) {
    report::JsonWriter json;
    json.value("</script><b>\"q\"\\\n\t");
    EXPECT_EQ(json.text(), R"("\u003c/script>\u003cb>\"q\"\\\n\u0009")");
}

TEST(JsonWriter, DoublesExactlyAndNonFiniteAsNull) {
    report::JsonWriter json;
    json.beginArray().value(0.1).value(1.0 / 3).value(std::numeric_limits<double>::quiet_NaN());
    json.value(std::numeric_limits<double>::infinity()).value(std::optional<double>{}).endArray();
    EXPECT_EQ(json.text(), "[0.1,0.3333333333333333,null,null,null]");
}

TEST(Report, DefaultPageIsNextToTheFirstDatabase) {
    EXPECT_EQ(defaultReportPath("runs/study.db"), std::filesystem::path("runs/study.html"));
    EXPECT_EQ(defaultReportPath("study"), std::filesystem::path("study.html"));
}

}  // namespace
}  // namespace bench_mpi

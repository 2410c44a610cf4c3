// The report's own parts that a page depends on: the data's JSON is safe inside <script> and
// keeps every double exactly (but what only a plot draws), its packing unpacks as the browser
// unpacks it; the default page is next to the first database.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <zlib.h>

#include "bench_mpi/report.hpp"
#include "gzip_base64.hpp"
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

TEST(JsonWriter, PlottedNumbersHaveSixDigits) {
    report::JsonWriter json;
    json.plotted({1.0 / 3, 123456789, 0.5, std::numeric_limits<double>::infinity()});
    EXPECT_EQ(json.text(), "[0.333333,1.23457e+08,0.5,null]");
}

// Base64 back to bytes, then gunzip (zlib, as DecompressionStream("gzip") does).
std::string unpacked(const std::string& text) {
    const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string bytes;
    std::uint32_t group = 0;
    int bits = 0;
    for (const char c : text) {
        if (c == '=') break;
        group = (group << 6) | static_cast<std::uint32_t>(digits.find(c));
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            bytes += static_cast<char>((group >> bits) & 0xff);
        }
    }
    z_stream stream{};
    EXPECT_EQ(inflateInit2(&stream, 15 + 16), Z_OK);  // gzip only
    std::string out(1 << 20, '\0');
    stream.next_in = reinterpret_cast<Bytef*>(bytes.data());
    stream.avail_in = static_cast<uInt>(bytes.size());
    stream.next_out = reinterpret_cast<Bytef*>(out.data());
    stream.avail_out = static_cast<uInt>(out.size());
    EXPECT_EQ(inflate(&stream, Z_FINISH), Z_STREAM_END);
    out.resize(stream.total_out);
    inflateEnd(&stream);
    return out;
}

TEST(GzipBase64, UnpacksToTheTextOfEveryLength) {
    for (const std::string text : {"", "a", "ab", "abc", "{\"runs\":[1,2,3]}"})
        EXPECT_EQ(unpacked(report::gzipBase64(text)), text) << text;
    std::string big;
    for (int i = 0; i < 5000; ++i)
        big +=
            "{\"runs\":" + std::to_string(i % 97) + ",\"present\":" + std::to_string(i % 89) + "},";
    const std::string packed = report::gzipBase64(big);
    EXPECT_EQ(unpacked(packed), big);
    EXPECT_LT(packed.size(), big.size() / 2);  // JSON's keys repeat
    EXPECT_EQ(packed.find_first_not_of(
                  "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/="),
              std::string::npos);
}

TEST(Report, DefaultPageIsNextToTheFirstDatabase) {
    EXPECT_EQ(defaultReportPath("runs/study.db"), std::filesystem::path("runs/study.html"));
    EXPECT_EQ(defaultReportPath("study"), std::filesystem::path("study.html"));
}

}  // namespace
}  // namespace bench_mpi

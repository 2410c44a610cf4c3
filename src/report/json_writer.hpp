#pragma once
// Writes JSON text as it goes: the report's data, read by the page's script. Safe inside an
// HTML <script> element: '<' is always written as \u003c.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bench_mpi::report {

class JsonWriter {
  public:
    JsonWriter& beginObject();
    JsonWriter& endObject();
    JsonWriter& beginArray();
    JsonWriter& endArray();
    // The name of the next member of the current object.
    JsonWriter& key(std::string_view name);
    JsonWriter& value(std::string_view text);
    JsonWriter& value(const char* text) { return value(std::string_view(text)); }
    JsonWriter& value(double number);  // NaN and infinities as null
    JsonWriter& value(std::int64_t number);
    JsonWriter& value(std::uint64_t number);
    JsonWriter& value(bool truth);
    JsonWriter& value(std::optional<double> number);
    JsonWriter& null();
    JsonWriter& values(const std::vector<double>& numbers);
    // Numbers a plot draws (curves, outliers), to kPlottedDigits significant digits: a curve of
    // a hundred points takes a third of the text it would at full precision.
    JsonWriter& plotted(const std::vector<double>& numbers);
    static constexpr int kPlottedDigits = 6;

    const std::string& text() const { return text_; }

  private:
    void separate();  // the comma before a value, unless it is the first of its container
    std::string text_;
    std::vector<bool> firstInContainer_;
    bool afterKey_ = false;
};

}  // namespace bench_mpi::report

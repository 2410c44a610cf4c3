#include <ctime>
#include <fstream>
#include <stdexcept>

#include "bench_mpi/report.hpp"
#include "bench_mpi/version.hpp"
#include "gzip_base64.hpp"
#include "page_assets.hpp"
#include "report_json.hpp"
#include "report_model.hpp"

namespace bench_mpi {

namespace {

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
    return text;
}

std::string htmlEscaped(const std::string& text) {
    std::string escaped;
    for (const char c : text) {
        if (c == '<')
            escaped += "&lt;";
        else if (c == '>')
            escaped += "&gt;";
        else if (c == '&')
            escaped += "&amp;";
        else if (c == '"')
            escaped += "&quot;";
        else
            escaped += c;
    }
    return escaped;
}

// page.html with each @NAME@ replaced by its text.
std::string filledPage(const std::vector<std::pair<std::string, std::string>>& fills) {
    std::string page = report::kPage_html;
    for (const auto& [name, text] : fills)
        for (std::size_t at = page.find(name); at != std::string::npos;
             at = page.find(name, at + text.size()))
            page.replace(at, name.size(), text);
    return page;
}

}  // namespace

WrittenReport writeReport(const std::vector<std::filesystem::path>& databases,
                          const std::filesystem::path& page) {
    std::vector<Study> studies;
    for (const auto& database : databases) studies.push_back(Study::open(database));
    const report::ReportModel model = report::reportModel(studies, utcNow());
    report::JsonWriter json;
    report::writeReportData(json, model);
    WrittenReport written;
    for (const report::DatabaseModel& database : model.databases) written.runs += database.runs;
    std::string title = "bench_mpi report: " + databases.front().filename().string();
    if (databases.size() > 1) title += " and " + std::to_string(databases.size() - 1) + " more";
    const std::string generator = std::string("bench_mpi ") + BENCH_MPI_VERSION;
    // The fills in this order: @DATA@ and @PLOTLY@ go last, so that nothing in them is
    // taken for a placeholder.
    const std::string text = filledPage({{"@TITLE@", htmlEscaped(title)},
                                         {"@GENERATOR@", htmlEscaped(generator)},
                                         {"@PLOTLY_VERSION@", report::kPlotlyVersion},
                                         {"@STYLE@", report::kPage_css},
                                         {"@SCRIPT@", report::kPage_js},
                                         {"@DATA@", report::gzipBase64(json.text())},
                                         {"@PLOTLY@", report::kPlotlyGzipBase64}});
    std::ofstream out(page, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(page.string() + ": cannot write the report");
    written.bytes = text.size();
    return written;
}

std::filesystem::path defaultReportPath(const std::filesystem::path& firstDatabase) {
    std::filesystem::path page = firstDatabase;
    return page.replace_extension(".html");
}

}  // namespace bench_mpi

#pragma once
// The report page's files and plotly.js, taken into the binary at build time
// (embed_page.cmake writes their definitions).

namespace bench_mpi::report {

extern const char* const kPage_html;  // with @TITLE@, @STYLE@, @DATA@, ... to fill in
extern const char* const kPage_css;
extern const char* const kPage_js;
extern const char* const kPlotlyGzipBase64;  // plotly.js, gzipped, in base64
extern const char* const kPlotlyVersion;     // "2.6.3"

}  // namespace bench_mpi::report

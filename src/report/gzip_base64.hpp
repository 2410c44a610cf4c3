#pragma once
// Text as the page holds its data and plotly.js: gzipped (zlib's deflate with a gzip header),
// then in base64. The page unpacks it with the browser's DecompressionStream("gzip").

#include <string>

namespace bench_mpi::report {

std::string gzipBase64(const std::string& text);

}  // namespace bench_mpi::report

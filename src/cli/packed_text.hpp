// Text packed for a web page: gzip (zlib), then base64, which the page unpacks
// with the browser's DecompressionStream('gzip'). The viewer's explanations
// are repetitive story texts: packing keeps a 5,000-point scan's page at a few
// megabytes instead of thirty.
#pragma once

#include <string>

namespace sdg::cli {

std::string gzip_base64(const std::string& text);

}  // namespace sdg::cli

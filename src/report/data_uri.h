#pragma once

// Files inside the page: base64 (RFC 4648, with padding) and data: URIs, so the report needs
// nothing beside it.

#include <string>

namespace sfnn::report {

std::string base64(const std::string& bytes);
// "data:<mime>;base64,..." of `bytes`.
std::string data_uri(const std::string& bytes, const std::string& mime);

}  // namespace sfnn::report

#pragma once

// Names that become file and folder names (a scene's export, a map's trials/<label>/ and
// starts/<label>.csv, a strategy's trials/<map>/<name>/) and CSV fields unquoted: one plain path
// component, so that no name writes outside its run folder or splits a row.

#include <algorithm>
#include <cctype>
#include <string>

#include "core/config.h"

namespace sfnn {

inline constexpr const char* kPlainNameRule =
    "a name of letters, digits, '_', '-' and '.' (not first), at most 100 characters";

inline bool is_plain_name(const std::string& name) {
  return !name.empty() && name.front() != '.' && name.size() <= 100 &&
         std::all_of(name.begin(), name.end(), [](unsigned char c) {
           return std::isalnum(c) || c == '_' || c == '-' || c == '.';
         });
}

// The string at `key`, refused at its line unless it is a plain name.
inline std::string plain_name(const MapReader& map, const std::string& key) {
  const std::string name = map.string(key);
  if (!is_plain_name(name)) map.get(key).fail_expected(kPlainNameRule);
  return name;
}

inline std::string plain_name_or(const MapReader& map, const std::string& key,
                                 const std::string& fallback) {
  return map.has(key) ? plain_name(map, key) : fallback;
}

}  // namespace sfnn

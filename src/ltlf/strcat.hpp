// Internal: string concatenation without operator+ chains (g++ 12 reports false -Wrestrict
// errors on some `"literal" + std::string` expressions at -O3).
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

namespace quasar::ltlf::detail {

inline void append(std::string& out, std::initializer_list<std::string_view> parts) {
  for (std::string_view p : parts) out.append(p.data(), p.size());
}

inline std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  append(out, parts);
  return out;
}

}  // namespace quasar::ltlf::detail

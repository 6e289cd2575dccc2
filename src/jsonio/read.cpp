#include "jsonio/read.hpp"

#include <algorithm>

namespace flax::jsonio {

SourceLocation location_of(std::string_view text, size_t offset, const std::string& file) {
  SourceLocation where{file, 1, 1};
  const size_t end = std::min(offset, text.size());
  for (size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else {
      ++where.column;
    }
  }
  return where;
}

std::string detail_of(std::string_view what) {
  // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ...": keep
  // what follows the position; for other exceptions, what follows the bracketed id.
  const size_t column = what.find("column ");
  if (column != std::string_view::npos) {
    const size_t detail = what.find(": ", column);
    if (detail != std::string_view::npos) return std::string(what.substr(detail + 2));
  }
  if (!what.empty() && what.front() == '[') {
    const size_t close = what.find("] ");
    if (close != std::string_view::npos) return std::string(what.substr(close + 2));
  }
  return std::string(what);
}

}  // namespace flax::jsonio

// Text inside HTML and SVG (the players, the renderers, the report's charts): the characters that
// markup would read as its own, replaced by their entities.
#pragma once

#include <string>
#include <string_view>

namespace flax {

inline std::string markup_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace flax

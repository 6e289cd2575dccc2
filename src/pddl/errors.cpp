#include "flax/errors.hpp"

namespace flax {

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ParseError::ParseError(const SourceLocation& where, const std::string& message)
    : FlaxError(ExitCode::kBadInput, where.str() + ": " + message), where_(where) {}

UnsupportedError::UnsupportedError(const SourceLocation& where, const std::string& feature)
    : FlaxError(ExitCode::kUnsupported, where.str() + ": unsupported: " + feature) {}

}  // namespace flax

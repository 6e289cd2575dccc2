// Reading JSON that other programs wrote (models, rules, maps, scenes, stats, sweeps, caches).
//
// The one place where nlohmann's exceptions become Flax's errors: a syntax error is
// "file:line:column: malformed JSON, expected WHAT: what nlohmann found" (exit 33), a number too
// large for any type is "file: malformed JSON, expected WHAT: ...", and a well-formed document of the wrong shape
// is reported through Node, which carries the JSON path of every value it hands out, so that the
// message names the member: "file: $.architecture.hidden: expected an integer, got string".
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "flax/errors.hpp"

namespace flax::jsonio {

// The 1-based line and column of the byte at `offset` (0-based; clamped to the text's end).
SourceLocation location_of(std::string_view text, size_t offset, const std::string& file);

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line L,
// column C: " prefix, which Flax prints its own way.
std::string detail_of(std::string_view nlohmann_what);

// Parses a whole document; `expected` says what the file should have been ("a flax model file").
// `file` is the file's name, or, with `position` false, a place that already says where the text
// is ("results.jsonl:12", one row of a file), which is then printed as it is.
template <class Json = nlohmann::json>
Json parse(std::string_view text, const std::string& file, std::string_view expected,
           bool position = true) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const typename Json::parse_error& e) {
    // e.byte is the 1-based index of the last character read, the one that did not fit.
    const std::string what =
        "malformed JSON, expected " + std::string(expected) + ": " + detail_of(e.what());
    if (!position) throw FlaxError(ExitCode::kBadInput, file + ": " + what);
    throw ParseError(location_of(text, e.byte == 0 ? 0 : e.byte - 1, file), what);
  } catch (const typename Json::out_of_range& e) {
    // A number too large for its type (nlohmann's out_of_range.406).
    throw FlaxError(ExitCode::kBadInput, file + ": malformed JSON, expected " +
                                             std::string(expected) + ": " + detail_of(e.what()));
  }
}

// The value as an integer of type T, if it is one: an integral number within T's range, written
// as an integer or as a float such as 3.0 or 1e3. Otherwise nullopt: no conversion here is
// undefined behaviour (a float past the type's range, or a fraction, is not an integer of T).
template <class T, class Json>
std::optional<T> integral(const Json& value) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>);
  using Limits = std::numeric_limits<T>;
  if (value.is_number_unsigned()) {
    const uint64_t v = value.template get<uint64_t>();
    if (v > static_cast<uint64_t>(Limits::max())) return std::nullopt;
    return static_cast<T>(v);
  }
  if (value.is_number_integer()) {
    const int64_t v = value.template get<int64_t>();
    if (v < 0 && !Limits::is_signed) return std::nullopt;
    if (Limits::is_signed && v < static_cast<int64_t>(Limits::min())) return std::nullopt;
    if (v > 0 && static_cast<uint64_t>(v) > static_cast<uint64_t>(Limits::max())) return std::nullopt;
    return static_cast<T>(v);
  }
  if (value.is_number_float()) {
    const double v = value.template get<double>();
    // [-2^digits, 2^digits) for signed T, [0, 2^digits) for unsigned: exactly T's range.
    const double bound = std::ldexp(1.0, Limits::digits);
    if (!std::isfinite(v) || v != std::trunc(v) || v >= bound) return std::nullopt;
    if (Limits::is_signed ? v < -bound : v < 0) return std::nullopt;
    return static_cast<T>(v);
  }
  return std::nullopt;
}

// "null", "boolean", "integer", "number", "string", "array" or "object".
template <class Json>
std::string kind_of(const Json& value) {
  if (value.is_number_integer()) return "integer";
  if (value.is_number()) return "number";
  return value.type_name();
}

// A value inside a document, with its path ("$.weights.encoder.values[3]"). Every accessor
// checks the type and fails with the path and what was expected; nothing throws nlohmann's
// exceptions. `prefix` goes between the file and the path ("bad model file: ").
template <class Json = nlohmann::json>
class Node {
 public:
  Node(const Json& value, std::string file, std::string prefix = "", std::string path = "$")
      : value_(&value), file_(std::move(file)), prefix_(std::move(prefix)), path_(std::move(path)) {}

  const Json& json() const { return *value_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(std::string_view what) const {
    throw FlaxError(ExitCode::kBadInput, file_ + ": " + prefix_ + path_ + ": " + std::string(what));
  }

  bool is_object() const { return value_->is_object(); }
  bool has(std::string_view key) const {
    return value_->is_object() && value_->find(std::string(key)) != value_->end();
  }
  // A member that must be there.
  Node operator[](std::string_view key) const {
    if (!value_->is_object()) fail("expected an object, got " + kind_of(*value_));
    const auto it = value_->find(std::string(key));
    if (it == value_->end()) fail("missing member \"" + std::string(key) + "\"");
    return child(*it, path_ + "." + std::string(key));
  }
  size_t size() const {
    if (!value_->is_array() && !value_->is_object()) {
      fail("expected an array, got " + kind_of(*value_));
    }
    return value_->size();
  }
  Node at(size_t index) const {
    if (!value_->is_array()) fail("expected an array, got " + kind_of(*value_));
    if (index >= value_->size()) fail("expected at least " + std::to_string(index + 1) + " entries");
    return child((*value_)[index], path_ + "[" + std::to_string(index) + "]");
  }
  std::string string() const {
    if (!value_->is_string()) fail("expected a string, got " + kind_of(*value_));
    return value_->template get<std::string>();
  }
  bool boolean() const {
    if (!value_->is_boolean()) fail("expected true or false, got " + kind_of(*value_));
    return value_->template get<bool>();
  }
  double number() const {
    if (!value_->is_number()) fail("expected a number, got " + kind_of(*value_));
    return value_->template get<double>();
  }
  // An integer within [lo, hi].
  int64_t integer(int64_t lo = std::numeric_limits<int64_t>::min(),
                  int64_t hi = std::numeric_limits<int64_t>::max()) const {
    if (!value_->is_number_integer()) fail("expected " + range(lo, hi) + ", got " + kind_of(*value_));
    if (value_->is_number_unsigned()) {
      const uint64_t v = value_->template get<uint64_t>();
      if (hi < 0 || v > static_cast<uint64_t>(hi)) {
        fail("expected " + range(lo, hi) + ", got " + std::to_string(v));
      }
      return static_cast<int64_t>(v);
    }
    const int64_t v = value_->template get<int64_t>();
    if (v < lo || v > hi) fail("expected " + range(lo, hi) + ", got " + std::to_string(v));
    return v;
  }
  std::vector<std::string> strings() const {
    std::vector<std::string> out(size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = at(i).string();
    return out;
  }

  // Optional members: the default when absent, the checked value when present.
  std::string string_or(std::string_view key, std::string fallback) const {
    return has(key) ? (*this)[key].string() : fallback;
  }
  double number_or(std::string_view key, double fallback) const {
    return has(key) ? (*this)[key].number() : fallback;
  }
  int64_t integer_or(std::string_view key, int64_t fallback,
                     int64_t lo = std::numeric_limits<int64_t>::min(),
                     int64_t hi = std::numeric_limits<int64_t>::max()) const {
    return has(key) ? (*this)[key].integer(lo, hi) : fallback;
  }

 private:
  static std::string range(int64_t lo, int64_t hi) {
    constexpr int64_t kMin = std::numeric_limits<int64_t>::min();
    constexpr int64_t kMax = std::numeric_limits<int64_t>::max();
    if (lo == kMin && hi == kMax) return "an integer";
    if (hi == kMax) return "an integer of at least " + std::to_string(lo);
    if (lo == kMin) return "an integer of at most " + std::to_string(hi);
    return "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  }

  Node child(const Json& value, std::string path) const {
    return Node(value, file_, prefix_, std::move(path));
  }

  const Json* value_;
  std::string file_;
  std::string prefix_;
  std::string path_;
};

}  // namespace flax::jsonio

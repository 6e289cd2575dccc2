// Option values shared by the `flax` subcommands, written the way Fast Downward users write them.
//
// Durations (every time limit, budget, cap and grace of every subcommand): a decimal number with
// an optional unit, "30", "30s", "0.5", "5m", "1.5h"; no unit means seconds. Memory sizes (every
// --memory-limit): a decimal number with an optional binary unit K, M, G or T (an optional "B" or
// "iB" after it, any case), "512M", "4G", "1.5g"; no unit means MiB. Sizes are rounded up to
// whole MiB. Exponents, signs, "inf" and "nan" are refused.
//
// Every refusal is one line naming the option, what was given (cut to a few dozen characters)
// and what is expected; the command exits with 2 (docs/exit-codes.md). Values are bounded
// (kMaxSeconds, kMaxMegabytes) so that no later arithmetic overflows.
//
// `-` as the domain or problem file of plan, score and validate reads it from standard input; at
// most one of a command's files may be `-`.
#pragma once

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"

namespace flax::cli {

inline constexpr double kMaxSeconds = 365.0 * 24 * 3600;    // a year
inline constexpr int64_t kMaxMegabytes = int64_t{1} << 30;  // 1 PiB

// What a user typed, short enough for a one-line message.
inline std::string shown(std::string_view text) {
  constexpr size_t kLimit = 24;
  if (text.size() <= kLimit) return std::string(text);
  return std::string(text.substr(0, kLimit)) + "...";
}

namespace detail {

// The decimal number at the front of `text` ("12", "0.5", ".5", "3.") and where it ends; nullopt
// when there is none. Only digits and one point: no sign, exponent or words.
inline std::optional<double> leading_decimal(std::string_view text, size_t* end) {
  size_t i = 0, digits = 0;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i, ++digits;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i, ++digits;
  }
  if (digits == 0) return std::nullopt;
  *end = i;
  // Digits alone never overflow strtod into an error: a huge value becomes inf, caught by the
  // callers' range checks.
  return std::strtod(std::string(text.substr(0, i)).c_str(), nullptr);
}

inline std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace detail

// A parsed value, or why the text is not one.
template <typename T>
struct Parsed {
  std::optional<T> value;
  std::string error;  // set when !value
};

// `allow_zero`: whether 0 is a value (a grace period, a minimum) or not (a time limit).
inline Parsed<double> parse_duration(std::string_view text, bool allow_zero = false) {
  const std::string expected =
      allow_zero ? "a duration >= 0 such as 0, 30, 30s, 5m or 1h"
                 : "a duration > 0 such as 30, 30s, 0.5, 5m or 1h";
  size_t end = 0;
  const std::optional<double> number = detail::leading_decimal(text, &end);
  if (!number) return {std::nullopt, "\"" + shown(text) + "\": expected " + expected};
  const std::string unit = detail::lower(text.substr(end));
  double scale = 0;
  if (unit.empty() || unit == "s") {
    scale = 1;
  } else if (unit == "m" || unit == "min") {
    scale = 60;
  } else if (unit == "h") {
    scale = 3600;
  } else {
    return {std::nullopt, "\"" + shown(text) + "\": unknown unit \"" + shown(unit) +
                              "\", expected s, m or h (" + expected + ")"};
  }
  const double seconds = *number * scale;
  if (!(seconds <= kMaxSeconds)) {
    return {std::nullopt, "\"" + shown(text) + "\": out of range, at most 8760h (a year)"};
  }
  if (seconds == 0 && !allow_zero) {
    return {std::nullopt, "\"" + shown(text) + "\": expected " + expected};
  }
  return {seconds, ""};
}

// 0 is a value ("no limit") for every memory option.
inline Parsed<int64_t> parse_megabytes(std::string_view text) {
  const std::string expected = "a size such as 512M, 4G or 2048 (MiB); 0 for none";
  size_t end = 0;
  const std::optional<double> number = detail::leading_decimal(text, &end);
  if (!number) return {std::nullopt, "\"" + shown(text) + "\": expected " + expected};
  std::string unit = detail::lower(text.substr(end));
  if (unit.size() >= 2 && unit.substr(1) == "ib") unit.resize(1);
  if (unit.size() == 2 && unit[1] == 'b') unit.resize(1);
  double megabytes_per_unit = 0;
  if (unit.empty() || unit == "m") {
    megabytes_per_unit = 1;
  } else if (unit == "k") {
    megabytes_per_unit = 1.0 / 1024;
  } else if (unit == "g") {
    megabytes_per_unit = 1024;
  } else if (unit == "t") {
    megabytes_per_unit = 1024.0 * 1024;
  } else {
    return {std::nullopt, "\"" + shown(text) + "\": unknown unit \"" + shown(text.substr(end)) +
                              "\", expected K, M, G or T (" + expected + ")"};
  }
  const double megabytes = std::ceil(*number * megabytes_per_unit);
  if (!(megabytes <= static_cast<double>(kMaxMegabytes))) {
    return {std::nullopt, "\"" + shown(text) + "\": out of range, at most 1024T"};
  }
  return {static_cast<int64_t>(megabytes), ""};
}

// CLI11 transforms: they rewrite the typed text into plain seconds / MiB before the option's
// own conversion, so option targets stay double / int64_t.
inline CLI::Validator Duration(bool allow_zero = false) {
  return CLI::Validator(
      [allow_zero](std::string& text) -> std::string {
        Parsed<double> parsed = parse_duration(text, allow_zero);
        if (!parsed.value) return parsed.error;
        text = fmt::format("{}", *parsed.value);  // shortest text that reads back exactly
        return "";
      },
      "DURATION", "duration");
}

inline CLI::Validator MemorySize() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        Parsed<int64_t> parsed = parse_megabytes(text);
        if (!parsed.value) return parsed.error;
        text = std::to_string(*parsed.value);
        return "";
      },
      "SIZE", "size");
}

// A whole number 0 .. `max` (counts, limits, seeds, step numbers). CLI11's own range checks
// print their bound in full (a 300-digit DBL_MAX) and let an overflowing integer through.
inline CLI::Validator WholeNumber(int64_t max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 19 &&
                            text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || std::stoll(text) > max) {
          return "\"" + shown(text) + "\": expected a whole number from 0 to " +
                 std::to_string(max);
        }
        return "";
      },
      "", "whole number");
}

// One line for any command-line error: "flax plan: --time-limit: ...; see flax plan --help".
inline std::string one_line_failure(const CLI::App* app, const CLI::Error& error) {
  std::string command = "flax";
  for (const CLI::App* sub = app; sub != nullptr;) {
    const CLI::App* next = nullptr;
    for (const CLI::App* child : sub->get_subcommands()) {
      if (child->parsed()) {
        command += " " + child->get_name();
        next = child;
        break;
      }
    }
    sub = next;
  }
  std::string what = error.what();
  while (!what.empty() && (what.back() == '\n' || what.back() == ' ')) what.pop_back();
  for (char& c : what) {
    if (c == '\n') c = ' ';
  }
  return command + ": " + what + "; see " + command + " --help\n";
}

// A file argument's text: standard input for "-", else the file (FlaxError 33 when unreadable).
inline std::string read_input(const std::string& path) {
  if (path != "-") return read_file(path);
  std::string text(std::istreambuf_iterator<char>(std::cin), {});
  if (std::cin.bad()) {
    throw FlaxError(ExitCode::kBadInput, "<stdin>: cannot read standard input");
  }
  return text;
}

// The name positions in messages use for an input: "<stdin>" for "-".
inline std::string input_label(const std::string& path) { return path == "-" ? "<stdin>" : path; }

// Refuses two inputs read from standard input in one call.
inline void at_most_one_stdin(const std::string& command, std::initializer_list<std::string> paths) {
  int from_stdin = 0;
  for (const std::string& path : paths) from_stdin += path == "-";
  if (from_stdin > 1) {
    throw FlaxError(ExitCode::kUsage,
                    command + ": only one of the input files can be '-' (standard input)");
  }
}

// load_task() with "-" for either file (not both).
inline LiftedTask load_task_arg(const std::string& command, const std::string& domain,
                                const std::string& problem) {
  at_most_one_stdin(command, {domain, problem});
  const std::string domain_text = read_input(domain);
  auto parsed_domain = parse_domain(domain_text, input_label(domain));
  return parse_problem(read_input(problem), input_label(problem), parsed_domain);
}

}  // namespace flax::cli

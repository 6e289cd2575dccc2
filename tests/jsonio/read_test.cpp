// jsonio: the one reader of outside JSON. Syntax errors become file:line:column, numbers out of
// range and wrong shapes name the file and the JSON path, and nothing escapes as nlohmann's own
// exceptions.
#include "jsonio/read.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace flax::jsonio {
namespace {

std::string error_of(const std::function<void()>& run) {
  try {
    run();
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kBadInput);
    return e.what();
  }
  return "(no error)";
}

TEST(JsonIo, LocationCountsLinesAndColumnsFromOne) {
  const std::string text = "{\n  \"a\": 1,\n  \"b\" 2\n}";
  EXPECT_EQ(location_of(text, 0, "f").str(), "f:1:1");
  EXPECT_EQ(location_of(text, 2, "f").str(), "f:2:1");
  EXPECT_EQ(location_of(text, text.find('2'), "f").str(), "f:3:7");
  EXPECT_EQ(location_of(text, 10'000, "f").str(), "f:4:2");  // clamped to the end
}

TEST(JsonIo, DetailDropsNlohmannsPrefix) {
  EXPECT_EQ(detail_of("[json.exception.parse_error.101] parse error at line 3, column 7: "
                      "syntax error while parsing object separator - unexpected number literal"),
            "syntax error while parsing object separator - unexpected number literal");
  EXPECT_EQ(detail_of("[json.exception.out_of_range.406] number overflow parsing '1e999'"),
            "number overflow parsing '1e999'");
  EXPECT_EQ(detail_of("plain"), "plain");
}

TEST(JsonIo, SyntaxErrorsNameFileLineAndColumn) {
  EXPECT_EQ(error_of([] { parse("{\n  \"a\": 1,\n  \"b\" 2\n}", "m.json", "a map"); }),
            "m.json:3:7: malformed JSON, expected a map: syntax error while parsing object "
            "separator - unexpected number literal; expected ':'");
  EXPECT_EQ(error_of([] { parse("", "e.json", "a map"); }).rfind("e.json:1:1: malformed JSON, expected a map: ", 0),
            0u);
  // A truncated file: the position is the end of the text.
  EXPECT_EQ(error_of([] { parse("{\"a\": [1,", "t.json", "a map"); }).rfind("t.json:1:10: ", 0), 0u);
  // Without a position, the place is printed as given (one row of a results file).
  EXPECT_EQ(error_of([] { parse("{", "r.jsonl:12", "a row", false); }).rfind("r.jsonl:12: malformed", 0),
            0u);
}

TEST(JsonIo, NumberOverflowIsBadInputNotACrash) {
  EXPECT_EQ(error_of([] { parse("{\"a\": 1e999}", "n.json", "a map"); }),
            "n.json: malformed JSON, expected a map: number overflow parsing '1e999'");
  EXPECT_EQ(error_of([] { parse<nlohmann::ordered_json>("[1e999]", "n.json", "a list"); }),
            "n.json: malformed JSON, expected a list: number overflow parsing '1e999'");
}

TEST(JsonIo, NodeNamesThePathOfAWrongValue) {
  const nlohmann::json doc = parse(
      R"({"architecture": {"hidden": "64", "rounds": 99}, "list": [1, "x"], "u": 18446744073709551615})",
      "m.json", "a model");
  const Node<> root(doc, "m.json", "bad model file: ");
  EXPECT_EQ(error_of([&] { root["architecture"]["hidden"].integer(); }),
            "m.json: bad model file: $.architecture.hidden: expected an integer, got string");
  EXPECT_EQ(error_of([&] { root["architecture"]["hidden"].integer(1, 4096); }),
            "m.json: bad model file: $.architecture.hidden: expected an integer from 1 to 4096, got string");
  EXPECT_EQ(error_of([&] { root["architecture"]["rounds"].integer(0, 64); }),
            "m.json: bad model file: $.architecture.rounds: expected an integer from 0 to 64, got 99");
  EXPECT_EQ(error_of([&] { root["architecture"]["latent"]; }),
            "m.json: bad model file: $.architecture: missing member \"latent\"");
  EXPECT_EQ(error_of([&] { root["list"].at(1).number(); }),
            "m.json: bad model file: $.list[1]: expected a number, got string");
  EXPECT_EQ(error_of([&] { root["list"].at(5); }),
            "m.json: bad model file: $.list: expected at least 6 entries");
  EXPECT_EQ(error_of([&] { root["list"]["x"]; }),
            "m.json: bad model file: $.list: expected an object, got array");
  EXPECT_EQ(error_of([&] { root["u"].integer(0, 4096); }),
            "m.json: bad model file: $.u: expected an integer from 0 to 4096, got 18446744073709551615");
  EXPECT_EQ(root["list"].at(0).integer(), 1);
  EXPECT_EQ(root.integer_or("absent", 7), 7);
  EXPECT_EQ(root["architecture"].integer_or("rounds", 7), 99);
  EXPECT_TRUE(root.has("u"));
  EXPECT_FALSE(root["list"].has("u"));
}

TEST(JsonIo, IntegralConvertsOnlyWhatFits) {
  const auto j = [](const char* text) { return nlohmann::json::parse(text); };
  EXPECT_EQ(integral<int64_t>(j("42")), 42);
  EXPECT_EQ(integral<int64_t>(j("-7")), -7);
  EXPECT_EQ(integral<int64_t>(j("3.0")), 3);
  EXPECT_EQ(integral<int64_t>(j("1e3")), 1000);
  EXPECT_EQ(integral<int64_t>(j("4.20059e+20")), std::nullopt);  // the fuzzer's input
  EXPECT_EQ(integral<int64_t>(j("9223372036854775808.0")), std::nullopt);  // 2^63
  EXPECT_EQ(integral<int64_t>(j("-9223372036854775808.0")), INT64_MIN);
  EXPECT_EQ(integral<int64_t>(j("18446744073709551615")), std::nullopt);
  EXPECT_EQ(integral<int64_t>(j("2.5")), std::nullopt);
  EXPECT_EQ(integral<int>(j("3000000000")), std::nullopt);
  EXPECT_EQ(integral<int>(j("-2147483648")), INT32_MIN);
  EXPECT_EQ(integral<uint64_t>(j("-1")), std::nullopt);
  EXPECT_EQ(integral<uint64_t>(j("18446744073709551615")), UINT64_MAX);
  EXPECT_EQ(integral<uint64_t>(j("1.8446744073709552e19")), std::nullopt);  // 2^64
  EXPECT_EQ(integral<int>(j("\"5\"")), std::nullopt);
  EXPECT_EQ(integral<int>(j("null")), std::nullopt);
}

}  // namespace
}  // namespace flax::jsonio

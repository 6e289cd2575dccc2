// The lexer: lower-cased views, comments skipped, positions 1-based, '?' splitting, balance.
#include "pddl/lexer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "flax/errors.hpp"

namespace flax::pddl {
namespace {

std::vector<std::string> texts(TokenStream& tokens) {
  std::vector<std::string> out;
  while (tokens.peek().kind != TokenKind::kEnd) {
    const Token& token = tokens.next();
    out.emplace_back(token.kind == TokenKind::kOpen    ? "("
                     : token.kind == TokenKind::kClose ? ")"
                                                       : std::string(token.text));
  }
  return out;
}

TEST(Lexer, LowerCasesSkipsCommentsAndSplitsVariables) {
  TokenStream tokens("(Aircraft?A ; a comment (with parens\n\t?B-c)", "f");
  EXPECT_EQ(texts(tokens), (std::vector<std::string>{"(", "aircraft", "?a", "?b-c", ")"}));
}

TEST(Lexer, PositionsAreOneBasedLinesAndColumns) {
  TokenStream tokens("(a\n  bc\n\t)", "f");
  tokens.next();
  const Token& a = tokens.next();
  EXPECT_EQ(a.line, 1);
  EXPECT_EQ(a.column, 2);
  const Token& bc = tokens.next();
  EXPECT_EQ(bc.line, 2);
  EXPECT_EQ(bc.column, 3);
  const Token& close = tokens.next();
  EXPECT_EQ(close.line, 3);
  EXPECT_EQ(close.column, 2);
  EXPECT_EQ(tokens.location(close).str(), "f:3:2");
  // Past the end the stream stays at its end token.
  EXPECT_EQ(tokens.next().kind, TokenKind::kEnd);
  EXPECT_EQ(tokens.next().kind, TokenKind::kEnd);
}

TEST(Lexer, RefusesUnbalancedAndTooDeepInput) {
  auto message = [](const std::string& text) {
    try {
      TokenStream tokens(text, "f");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("<accepted>");
  };
  EXPECT_EQ(message("(a (b)\n"), "f:1:1: '(' is never closed, expected a matching ')'");
  EXPECT_EQ(message("(a))"), "f:1:4: unmatched ')', expected every ')' to close an earlier '('");
  std::string deep(TokenStream::kMaxDepth, '(');
  deep += std::string(TokenStream::kMaxDepth, ')');
  EXPECT_EQ(message(deep), "<accepted>");
  EXPECT_EQ(message("(" + deep + ")"),
            "f:1:201: parentheses nested more than 200 deep, expected a shallower expression");
  EXPECT_EQ(message("(a\x7f)"),
            "f:1:3: unexpected control character 0x7f, expected a name, '(' or ')'");
}

TEST(Lexer, DescribesTokensForMessages) {
  TokenStream tokens("(x " + std::string(50, 'y') + ")", "f");
  EXPECT_EQ(describe(tokens.next()), "'('");
  EXPECT_EQ(describe(tokens.next()), "'x'");
  EXPECT_EQ(describe(tokens.next()), "'" + std::string(40, 'y') + "...'");
  EXPECT_EQ(describe(tokens.next()), "')'");
  EXPECT_EQ(describe(tokens.next()), "end of file");
}

TEST(Errors, SourceLocationWithoutPositionIsTheFile) {
  EXPECT_EQ((SourceLocation{"a.pddl", 0, 0}).str(), "a.pddl");
  EXPECT_EQ((SourceLocation{"a.pddl", 3, 7}).str(), "a.pddl:3:7");
  UnsupportedError error(SourceLocation{"a.pddl", 1, 2}, "x");
  EXPECT_EQ(std::string(error.what()), "a.pddl:1:2: unsupported: x");
  EXPECT_EQ(error.code(), ExitCode::kUnsupported);
}

}  // namespace
}  // namespace flax::pddl

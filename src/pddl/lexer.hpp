// The PDDL lexer: splits text into parentheses and symbols, skipping `;` comments.
//
// Contract:
// - The text is lower-cased once (PDDL names are case-insensitive); every token's text is a view
//   into that copy, so tokens cost no allocation and stay valid as long as the TokenStream.
// - Construction checks that parentheses balance and nest at most kMaxDepth deep, so a parser
//   that walks the tokens can recurse without bound checks and never meets a stray ')'.
// - Errors are ParseErrors naming file:line:column (1-based; a tab counts as one column).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "flax/errors.hpp"

namespace flax::pddl {

enum class TokenKind : uint8_t { kOpen, kClose, kSymbol, kEnd };

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string_view text;  // lower-cased; empty for kEnd
  int32_t line = 0;
  int32_t column = 0;
};

class TokenStream {
 public:
  static constexpr int kMaxDepth = 200;

  TokenStream(std::string_view text, std::string file);
  TokenStream(const TokenStream&) = delete;
  TokenStream& operator=(const TokenStream&) = delete;

  const std::string& file() const { return file_; }
  const Token& peek() const { return tokens_[position_]; }
  const Token& peek_at(size_t ahead) const {
    size_t index = position_ + ahead;
    return tokens_[index < tokens_.size() ? index : tokens_.size() - 1];
  }
  const Token& next() {
    const Token& token = tokens_[position_];
    if (position_ + 1 < tokens_.size()) ++position_;
    return token;
  }
  SourceLocation location(const Token& token) const {
    return SourceLocation{file_, token.line, token.column};
  }

 private:
  std::string file_;
  std::string lowered_;
  std::vector<Token> tokens_;  // always ends with one kEnd token
  size_t position_ = 0;
};

// "'name'", "'('", "')'" or "end of file": how a message names the token it stopped at.
std::string describe(const Token& token);

}  // namespace flax::pddl

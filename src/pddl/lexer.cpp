#include "pddl/lexer.hpp"

#include <cstdio>

namespace flax::pddl {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// A '?' always starts a variable, even glued to a name: published domains write `(aircraft?a)`.
bool ends_symbol(char c) { return is_space(c) || c == '(' || c == ')' || c == ';' || c == '?'; }

}  // namespace

TokenStream::TokenStream(std::string_view text, std::string file)
    : file_(std::move(file)), lowered_(text) {
  for (char& c : lowered_) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  tokens_.reserve(lowered_.size() / 4 + 1);
  std::vector<Token> open;  // unclosed '(' tokens, innermost last
  const std::string_view all(lowered_);
  int line = 1;
  size_t line_start = 0;
  size_t i = 0;
  auto column_of = [&](size_t at) { return static_cast<int32_t>(at - line_start + 1); };
  while (i < all.size()) {
    char c = all[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
    } else if (is_space(c)) {
      ++i;
    } else if (c == ';') {
      while (i < all.size() && all[i] != '\n') ++i;
    } else if (c == '(' || c == ')') {
      Token token{c == '(' ? TokenKind::kOpen : TokenKind::kClose, all.substr(i, 1), line,
                  column_of(i)};
      if (c == '(') {
        if (static_cast<int>(open.size()) >= kMaxDepth) {
          throw ParseError(location(token), "parentheses nested more than " +
                                                std::to_string(kMaxDepth) +
                                                " deep, expected a shallower expression");
        }
        open.push_back(token);
      } else {
        if (open.empty()) {
          throw ParseError(location(token),
                           "unmatched ')', expected every ')' to close an earlier '('");
        }
        open.pop_back();
      }
      tokens_.push_back(token);
      ++i;
    } else {
      unsigned char byte = static_cast<unsigned char>(c);
      if (byte < 0x20 || byte == 0x7f) {
        char message[80];
        std::snprintf(message, sizeof message,
                      "unexpected control character 0x%02x, expected a name, '(' or ')'", byte);
        throw ParseError(SourceLocation{file_, line, column_of(i)}, message);
      }
      size_t start = i++;
      while (i < all.size() && !ends_symbol(all[i])) {
        unsigned char b = static_cast<unsigned char>(all[i]);
        if (b < 0x20 || b == 0x7f) break;
        ++i;
      }
      tokens_.push_back(
          Token{TokenKind::kSymbol, all.substr(start, i - start), line, column_of(start)});
    }
  }
  if (!open.empty()) {
    throw ParseError(location(open.back()), "'(' is never closed, expected a matching ')'");
  }
  tokens_.push_back(Token{TokenKind::kEnd, {}, line, column_of(i)});
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::kOpen:
      return "'('";
    case TokenKind::kClose:
      return "')'";
    case TokenKind::kEnd:
      return "end of file";
    case TokenKind::kSymbol:
      break;
  }
  // Appending (not operator+ on literals) sidesteps a false -Wrestrict of g++ 12.
  constexpr size_t kShown = 40;
  std::string text;
  text.reserve(kShown + 5);
  text.push_back('\'');
  text.append(token.text.substr(0, kShown));
  if (token.text.size() > kShown) text.append("...");
  text.push_back('\'');
  return text;
}

}  // namespace flax::pddl

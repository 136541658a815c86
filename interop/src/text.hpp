// text.hpp — line splitting, tokens with columns and binary detection (internal).
#ifndef BICOPTER_INTEROP_TEXT_HPP
#define BICOPTER_INTEROP_TEXT_HPP

#include <optional>
#include <string>
#include <vector>

#include "bicopter/interop/model.hpp"

namespace bicopter::interop::detail {

struct Line {
  std::string text;  ///< without the line terminator
  int number = 0;
};

/// 3 if text starts with a UTF-8 byte order mark, else 0. Every reader skips it (as TOML and
/// JSON readers do): editors on Windows write one.
std::size_t bom_size(const std::string& text);

/// Splits at '\n' (dropping a '\r' before it), after a byte order mark.
std::vector<Line> split_lines(const std::string& text);

/// Rejects NUL bytes, control characters other than tab/CR/LF, and invalid UTF-8 (after a
/// byte order mark).
std::optional<Diagnostic> check_text(const std::string& text, const std::string& file);

struct Token {
  std::string text;
  int column = 0;  ///< 1-based
};

/// Whitespace-separated tokens of s, whose first character is at column `first_column`.
std::vector<Token> tokenize(const std::string& s, int first_column = 1);

std::string trim(const std::string& s);
/// Column (1-based) of the first non-blank character of s at or after pos.
int column_of_first(const std::string& s, std::size_t pos = 0);

}  // namespace bicopter::interop::detail

#endif  // BICOPTER_INTEROP_TEXT_HPP

// text.cpp — see text.hpp.
#include "text.hpp"

namespace bicopter::interop::detail {

std::size_t bom_size(const std::string& text) {
  return text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
}

std::vector<Line> split_lines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t start = bom_size(text);
  int n = 1;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    const bool last = end == std::string::npos;
    if (last) end = text.size();
    std::string s = text.substr(start, end - start);
    if (!s.empty() && s.back() == '\r') s.pop_back();
    if (!(last && s.empty())) lines.push_back({s, n});
    if (last) break;
    start = end + 1;
    ++n;
  }
  return lines;
}

std::optional<Diagnostic> check_text(const std::string& text, const std::string& file) {
  int line = 1, column = 1;
  std::size_t i = bom_size(text);
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      column = 1;
      ++i;
      continue;
    }
    if (c == '\r' && i + 1 < text.size() && text[i + 1] != '\n') {
      return Diagnostic{{file, line, column},
                        "stray carriage return (line breaks are LF or CR LF)"};
    }
    if (c < 0x20 && c != '\t' && c != '\r') {
      return Diagnostic{{file, line, column},
                        "binary data: control character 0x" +
                            std::string(1, "0123456789abcdef"[c >> 4]) +
                            std::string(1, "0123456789abcdef"[c & 15]) + " (not a text file?)"};
    }
    std::size_t len = 1;
    if (c >= 0x80) {
      if (c >= 0xC2 && c <= 0xDF)
        len = 2;
      else if (c >= 0xE0 && c <= 0xEF)
        len = 3;
      else if (c >= 0xF0 && c <= 0xF4)
        len = 4;
      else
        len = 0;
      bool ok = len != 0 && i + len <= text.size();
      for (std::size_t k = 1; ok && k < len; ++k) {
        ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
      }
      if (!ok)
        return Diagnostic{{file, line, column}, "binary data: invalid UTF-8 (not a text file?)"};
    }
    if (c == 0x7F) return Diagnostic{{file, line, column}, "binary data: control character 0x7f"};
    i += len;
    ++column;
  }
  return std::nullopt;
}

std::vector<Token> tokenize(const std::string& s, int first_column) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i >= s.size()) break;
    const std::size_t b = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    out.push_back({s.substr(b, i - b), first_column + static_cast<int>(b)});
  }
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

int column_of_first(const std::string& s, std::size_t pos) {
  const auto b = s.find_first_not_of(" \t", pos);
  return static_cast<int>((b == std::string::npos ? s.size() : b) + 1);
}

}  // namespace bicopter::interop::detail

// bicopter/output/text.hpp — text from paths and names, made safe to embed in generated files.
#ifndef BICOPTER_OUTPUT_TEXT_HPP
#define BICOPTER_OUTPUT_TEXT_HPP

#include <string>
#include <string_view>

namespace bicopter::output {

/// `text` on one line, for a comment in generated code or configuration: a backslash becomes
/// "\\", control characters become escapes ("\n", "\t", "\x1b"), so nothing can end the comment
/// line, splice the next one (a trailing backslash) or start a new one (`#error`).
std::string one_line(std::string_view text);

}  // namespace bicopter::output

#endif  // BICOPTER_OUTPUT_TEXT_HPP

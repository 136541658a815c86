// bicopter/report/document.hpp — the report as a list of blocks, rendered both to Markdown and to
// one self-contained HTML page (figures inline as SVG), so the two can never say different things.
//
// Text may hold Markdown links [label](href) and **bold**; both renderers understand them.
#ifndef BICOPTER_REPORT_DOCUMENT_HPP
#define BICOPTER_REPORT_DOCUMENT_HPP

#include <string>
#include <vector>

namespace bicopter {

struct Block {
  enum class Kind { Heading, Paragraph, Bullets, Table, Figure };
  Kind kind = Kind::Paragraph;
  int level = 0;                               ///< heading level
  std::string text;                            ///< heading, paragraph, figure caption
  std::vector<std::string> items;              ///< bullets, or the table header
  std::vector<std::vector<std::string>> rows;  ///< table rows
  std::string svg, file;                       ///< figure: inline SVG and its file (relative)
};

class Document {
 public:
  void heading(int level, std::string text);
  void paragraph(std::string text);
  void bullets(std::vector<std::string> items);
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);
  /// `file` is where the same SVG is written beside the report (Markdown shows that file).
  void figure(std::string caption, std::string svg, std::string file);

  std::string markdown() const;
  std::string html(const std::string& title) const;
  const std::vector<Block>& blocks() const noexcept { return blocks_; }

 private:
  std::vector<Block> blocks_;
};

/// HTML text escaping, then [label](href) → <a>, **x** → <strong>.
std::string inline_html(const std::string& text);

/// The id of a heading in the HTML (and GitHub's Markdown anchor for plain ASCII headings):
/// lower-case letters, digits and '_' kept, spaces and '-' → '-', the rest dropped.
std::string anchor_of(const std::string& heading);

/// A number for a table or a sentence: printf_format ("%.3f") applied to v, "n/a" when v is not
/// finite.
std::string format_number(const char* printf_format, double v);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_DOCUMENT_HPP

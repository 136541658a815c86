#include "bicopter/report/document.hpp"

#include <cmath>
#include <cstdio>

#include "bicopter/report/svg_chart.hpp"

namespace bicopter {

namespace {

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string anchor_of(const std::string& text) {
  std::string a;
  for (char c : text) {
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_') {
      a += c;
    } else if (c >= 'A' && c <= 'Z') {
      a += static_cast<char>(c - 'A' + 'a');
    } else if (c == ' ' || c == '-') {
      a += '-';
    }
  }
  return a;
}

namespace {

const char* const kStyle = R"css(
body { font-family: sans-serif; max-width: 1100px; margin: 1em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
figure { margin: 0.8em 0; }
figcaption { font-size: 0.85em; color: #555; }
.banner { border: 2px solid #b35900; background: #fff4e6; padding: 0.6em 1em; }
)css";

}  // namespace

std::string inline_html(const std::string& text) {
  const std::string t = escape_xml(text);
  std::string out;
  bool bold = false;
  for (std::size_t i = 0; i < t.size();) {
    if (t.compare(i, 2, "**") == 0) {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      i += 2;
      continue;
    }
    if (t[i] == '[') {
      const std::size_t close = t.find("](", i);
      const std::size_t end = close == std::string::npos ? close : t.find(')', close);
      if (close != std::string::npos && end != std::string::npos && t.find('[', i + 1) > close) {
        out += "<a href=\"" + t.substr(close + 2, end - close - 2) + "\">" +
               t.substr(i + 1, close - i - 1) + "</a>";
        i = end + 1;
        continue;
      }
    }
    out += t[i++];
  }
  if (bold) out += "</strong>";
  return out;
}

void Document::heading(int level, std::string text) {
  Block b;
  b.kind = Block::Kind::Heading;
  b.level = level;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
}

void Document::paragraph(std::string text) {
  Block b;
  b.kind = Block::Kind::Paragraph;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
}

void Document::bullets(std::vector<std::string> items) {
  Block b;
  b.kind = Block::Kind::Bullets;
  b.items = std::move(items);
  blocks_.push_back(std::move(b));
}

void Document::table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  Block b;
  b.kind = Block::Kind::Table;
  b.items = std::move(header);
  b.rows = std::move(rows);
  blocks_.push_back(std::move(b));
}

void Document::figure(std::string caption, std::string svg, std::string file) {
  Block b;
  b.kind = Block::Kind::Figure;
  b.text = std::move(caption);
  b.svg = std::move(svg);
  b.file = std::move(file);
  blocks_.push_back(std::move(b));
}

std::string Document::markdown() const {
  std::string s;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::Heading:
        s += std::string(static_cast<std::size_t>(b.level), '#') + " " + b.text + "\n\n";
        break;
      case Block::Kind::Paragraph: s += b.text + "\n\n"; break;
      case Block::Kind::Bullets:
        for (const std::string& i : b.items) s += "- " + i + "\n";
        s += "\n";
        break;
      case Block::Kind::Table: {
        s += "|";
        for (const std::string& h : b.items) s += " " + md_cell(h) + " |";
        s += "\n|";
        for (std::size_t i = 0; i < b.items.size(); ++i) s += " --- |";
        s += "\n";
        for (const auto& row : b.rows) {
          s += "|";
          for (const std::string& c : row) s += " " + md_cell(c) + " |";
          s += "\n";
        }
        s += "\n";
        break;
      }
      case Block::Kind::Figure: s += "![" + b.text + "](" + b.file + ")\n\n"; break;
    }
  }
  return s;
}

std::string Document::html(const std::string& title) const {
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                  escape_xml(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::Heading: {
        const std::string h = "h" + std::to_string(b.level);
        s +=
            "<" + h + " id=\"" + anchor_of(b.text) + "\">" + inline_html(b.text) + "</" + h + ">\n";
        break;
      }
      case Block::Kind::Paragraph: s += "<p>" + inline_html(b.text) + "</p>\n"; break;
      case Block::Kind::Bullets:
        s += "<ul>\n";
        for (const std::string& i : b.items) s += "<li>" + inline_html(i) + "</li>\n";
        s += "</ul>\n";
        break;
      case Block::Kind::Table:
        s += "<table>\n<tr>";
        for (const std::string& h : b.items) s += "<th>" + inline_html(h) + "</th>";
        s += "</tr>\n";
        for (const auto& row : b.rows) {
          s += "<tr>";
          for (const std::string& c : row) s += "<td>" + inline_html(c) + "</td>";
          s += "</tr>\n";
        }
        s += "</table>\n";
        break;
      case Block::Kind::Figure:
        s += "<figure>\n" + b.svg + "<figcaption>" + inline_html(b.text) + " (<a href=\"" +
             escape_xml(b.file) + "\">" + escape_xml(b.file) + "</a>)</figcaption>\n</figure>\n";
        break;
    }
  }
  s += "</body>\n</html>\n";
  return s;
}

std::string format_number(const char* printf_format, double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, v);
  return buf;
}

}  // namespace bicopter

// bicopter/report/svg_chart.hpp — small line charts as standalone SVG text, so the report needs no
// plotting tool and its HTML embeds every figure inline (no external files to render).
#ifndef BICOPTER_REPORT_SVG_CHART_HPP
#define BICOPTER_REPORT_SVG_CHART_HPP

#include <string>
#include <vector>

namespace bicopter {

struct Series {
  std::string label;
  std::vector<double> x, y;  ///< equal length; non-finite points break the line
  bool dashed = false;
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  int width = 760, height = 300;
};

/// An <svg> element with xmlns (valid as a file and inline in HTML). Colours follow the series
/// order. Throws std::invalid_argument when a series' x and y lengths differ.
std::string render_svg(const Chart& chart);

/// Text made safe for XML/HTML character data and attribute values (& < > ").
std::string escape_xml(const std::string& s);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_SVG_CHART_HPP

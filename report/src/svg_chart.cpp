#include "bicopter/report/svg_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace bicopter {

namespace {

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string fmt(const char* f, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// A "nice" tick step (1, 2 or 5 × 10^n) giving about `target` intervals over `span`.
double tick_step(double span, int target) {
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  return (r < 1.5 ? 1.0 : r < 3.5 ? 2.0 : r < 7.5 ? 5.0 : 10.0) * mag;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(),
         hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  void settle() {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
      const double pad = std::max(1e-3, 0.05 * std::fabs(hi));
      lo -= pad;
      hi += pad;
    }
  }
};

}  // namespace

std::string render_svg(const Chart& c) {
  Range xr, yr;
  for (const Series& s : c.series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("chart '" + c.title + "': series '" + s.label +
                                  "' has x and y of different lengths");
    for (double v : s.x) xr.add(v);
    for (double v : s.y) yr.add(v);
  }
  xr.settle();
  yr.settle();
  const double ystep = tick_step(yr.hi - yr.lo, 5);
  yr.lo = std::floor(yr.lo / ystep) * ystep;
  yr.hi = std::ceil(yr.hi / ystep) * ystep;
  const double xstep = tick_step(xr.hi - xr.lo, 8);

  const double left = 64, right = 16, top = 28, bottom = 44;
  const double pw = c.width - left - right, ph = c.height - top - bottom;
  auto px = [&](double x) { return left + (x - xr.lo) / (xr.hi - xr.lo) * pw; };
  auto py = [&](double y) { return top + (yr.hi - y) / (yr.hi - yr.lo) * ph; };

  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"" +
                  std::to_string(c.width) + "\" height=\"" + std::to_string(c.height) +
                  "\" viewBox=\"0 0 " + std::to_string(c.width) + " " + std::to_string(c.height) +
                  "\" font-family=\"sans-serif\" font-size=\"11\">\n<title>" + escape_xml(c.title) +
                  "</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + fmt("%.1f", left + pw / 2) +
       "\" y=\"16\" text-anchor=\"middle\" font-size=\"13\">" + escape_xml(c.title) + "</text>\n";
  // Grid and tick labels.
  for (double y = yr.lo; y <= yr.hi + 0.5 * ystep; y += ystep) {
    const std::string yy = fmt("%.1f", py(y));
    s += "<line x1=\"" + fmt("%.1f", left) + "\" x2=\"" + fmt("%.1f", left + pw) + "\" y1=\"" + yy +
         "\" y2=\"" + yy + "\" stroke=\"#ddd\"/>\n<text x=\"" + fmt("%.1f", left - 4) + "\" y=\"" +
         yy + "\" dy=\"4\" text-anchor=\"end\">" +
         fmt("%g", std::fabs(y) < 1e-9 * ystep ? 0.0 : y) + "</text>\n";
  }
  for (double x = std::ceil(xr.lo / xstep) * xstep; x <= xr.hi + 1e-9 * xstep; x += xstep) {
    const std::string xx = fmt("%.1f", px(x));
    s += "<line x1=\"" + xx + "\" x2=\"" + xx + "\" y1=\"" + fmt("%.1f", top) + "\" y2=\"" +
         fmt("%.1f", top + ph) + "\" stroke=\"#eee\"/>\n<text x=\"" + xx + "\" y=\"" +
         fmt("%.1f", top + ph + 14) + "\" text-anchor=\"middle\">" + fmt("%g", x) + "</text>\n";
  }
  s += "<rect x=\"" + fmt("%.1f", left) + "\" y=\"" + fmt("%.1f", top) + "\" width=\"" +
       fmt("%.1f", pw) + "\" height=\"" + fmt("%.1f", ph) + "\" fill=\"none\" stroke=\"#444\"/>\n";
  s += "<text x=\"" + fmt("%.1f", left + pw / 2) + "\" y=\"" + std::to_string(c.height - 8) +
       "\" text-anchor=\"middle\">" + escape_xml(c.x_label) + "</text>\n";
  s += "<text transform=\"translate(14," + fmt("%.1f", top + ph / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">" + escape_xml(c.y_label) + "</text>\n";

  // Data, then the legend (top right, inside the plot).
  for (std::size_t i = 0; i < c.series.size(); ++i) {
    const Series& ser = c.series[i];
    const char* colour = kColours[i % std::size(kColours)];
    std::string points;
    auto flush = [&] {
      if (!points.empty())
        s += std::string("<polyline class=\"series\" fill=\"none\" stroke=\"") + colour +
             "\" stroke-width=\"1.4\"" + (ser.dashed ? " stroke-dasharray=\"5,3\"" : "") +
             " points=\"" + points + "\"/>\n";
      points.clear();
    };
    for (std::size_t k = 0; k < ser.x.size(); ++k) {
      if (!std::isfinite(ser.x[k]) || !std::isfinite(ser.y[k])) {
        flush();
        continue;
      }
      if (!points.empty()) points += ' ';
      points += fmt("%.1f", px(ser.x[k])) + "," + fmt("%.1f", py(ser.y[k]));
    }
    flush();
  }
  if (!c.series.empty()) {
    s += "<rect x=\"" + fmt("%.1f", left + pw - 156) + "\" y=\"" + fmt("%.1f", top + 3) +
         "\" width=\"152\" height=\"" +
         fmt("%.1f", 14.0 * static_cast<double>(c.series.size()) + 4) +
         "\" fill=\"white\" fill-opacity=\"0.85\"/>\n";
  }
  for (std::size_t i = 0; i < c.series.size(); ++i) {
    const double ly = top + 12 + 14.0 * static_cast<double>(i);
    const double lx = left + pw - 150;
    s += std::string("<line x1=\"") + fmt("%.1f", lx) + "\" x2=\"" + fmt("%.1f", lx + 18) +
         "\" y1=\"" + fmt("%.1f", ly) + "\" y2=\"" + fmt("%.1f", ly) + "\" stroke=\"" +
         kColours[i % std::size(kColours)] + "\" stroke-width=\"2\"" +
         (c.series[i].dashed ? " stroke-dasharray=\"5,3\"" : "") + "/>\n<text x=\"" +
         fmt("%.1f", lx + 22) + "\" y=\"" + fmt("%.1f", ly) + "\" dy=\"4\">" +
         escape_xml(c.series[i].label) + "</text>\n";
  }
  s += "</svg>\n";
  return s;
}

std::string escape_xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace bicopter

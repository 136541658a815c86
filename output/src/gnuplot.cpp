// gnuplot.cpp — see gnuplot.hpp.
#include "bicopter/output/gnuplot.hpp"

#include "bicopter/output/tool.hpp"

namespace bicopter::output {

namespace {

// The longest run bicopter draws (robust_alternating: 36 s, 1801 trace rows, three figures as
// PNG and SVG) takes 0.64 s of gnuplot on the 2-core development machine; one still running
// after a minute (~100x that) is hung, as gnuplot has been (a deadlock) before.
constexpr std::chrono::seconds kGnuplotLimit{60};

}  // namespace

std::string gnuplot_string(std::string_view text) {
  std::string s = "'";
  for (char c : text) {
    if (c == '\'') {
      s += "\u2019";  // not '': gnuplot reads '' right after the opening quote as the whole string
    } else {
      const auto u = static_cast<unsigned char>(c);
      s += u < 0x20 || u == 0x7f ? ' ' : c;
    }
  }
  return s + "'";
}

std::string gnuplot_csv_figures(std::string_view comment, std::string_view body) {
  std::string s = "# ";
  s += comment;
  s += R"gp(
set datafile separator ","
set key autotitle columnhead
set grid
do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 1000,700 noenhanced } else { set terminal svg size 1000,700 noenhanced }
)gp";
  s += body;
  return s + "}\n";
}

bool render_plots(const std::string& dir, const std::string& script, std::string& message,
                  const std::string& program) {
  const ToolRun r = run_tool({program, script}, dir, dir + "/gnuplot.log", kGnuplotLimit);
  if (r.outcome == ToolRun::Outcome::NotFound) {
    message = program + " not found: plots skipped (install gnuplot-nox)";
    return false;
  }
  if (r.outcome != ToolRun::Outcome::Ok) {
    std::string log = r.log;
    while (!log.empty() && log.back() == '\n') log.pop_back();
    throw ToolError(program + " " + r.what() + " on " + script +
                    (log.empty() ? std::string() : ":\n" + log));
  }
  return true;
}

}  // namespace bicopter::output

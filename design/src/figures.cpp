// The design's figures: the membership layout (paper Figure 8) and, per rotor, the designed
// curve against the curves realised by both fits (Figures 9–10).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "bicopter/output/directory_output.hpp"
#include "bicopter/output/gnuplot.hpp"
#include "design/design.hpp"

namespace design {

namespace output = bicopter::output;

namespace {

std::string membership_data(const Design& d, const std::vector<double>& grid) {
  std::ostringstream out;
  out << "error_deg";
  for (const sim::TskRule& r : d.header.rules) out << "," << r.name;
  out << "\n";
  for (double e : grid) {
    out << e;
    for (const sim::TskRule& r : d.header.rules) out << "," << tsk::membership(r.term, e);
    out << "\n";
  }
  return out.str();
}

std::string curve_data(const Design& d, const DesignResult& r, const std::vector<double>& grid) {
  std::ostringstream out;
  out << "error_deg,designed1_pct,local1_pct,least_squares1_pct,designed2_pct,local2_pct,"
         "least_squares2_pct\n";
  for (double e : grid) {
    out << e;
    for (int j = 0; j < 2; ++j) {
      out << "," << d.rotor[j].curve.value(e) << "," << realised(r.local_model, j, e) << ","
          << realised(r.least_squares_model, j, e);
    }
    out << "\n";
  }
  return out.str();
}

// The layout's interesting part: out to 1.25 × the outermost finite breakpoint.
double zoom_deg(const Design& d) {
  double x = 0.0;
  for (const sim::TskRule& r : d.header.rules) {
    for (double p : {r.term.a, r.term.b, r.term.c, r.term.d}) {
      if (std::isfinite(p)) x = std::max(x, std::abs(p));
    }
  }
  return std::min(1.25 * x, std::max(-d.header.input_min_deg, d.header.input_max_deg));
}

std::string script(const Design& d, const DesignResult& r) {
  std::ostringstream gp;
  const double zoom = zoom_deg(d);
  const std::string& name = d.header.name;
  const auto n = d.header.rules.size();
  gp << "# Draws the design figures from membership.csv and curves.csv (run: gnuplot plot.gp).\n"
        "set datafile separator \",\"\nset grid\nset xlabel \"error e [deg]\"\n"
     << "set xrange [" << -zoom << ":" << zoom
     << "]\n"
        "do for [fmt in \"png svg\"] {\n"
        "  if (fmt eq \"png\") { set terminal pngcairo size 1000,500 noenhanced } "
        "else { set terminal svg size 1000,500 noenhanced }\n"
        "  set output \"membership.\".fmt\n  set title "
     << output::gnuplot_string(name + ": membership functions of e")
     << "\n  set ylabel \"membership\"\n"
     << "  set yrange [0:1.1]\n  set key outside right\n  plot for [i=2:" << n + 1
     << "] \"membership.csv\" using 1:i with lines lw 2 title columnhead(i)\n"
        "  set yrange [*:*]\n  set key below\n";
  for (int j = 0; j < 2; ++j) {
    const int c = 2 + 3 * j;
    std::ostringstream title;
    title << name << ": rotor " << j + 1 << " control curve (RMS gap: local rule "
          << std::setprecision(3) << r.local_gap[j].rms_pct << " %, least squares "
          << r.least_squares_gap[j].rms_pct << " %)";
    gp << "  set output \"curve_rotor" << j + 1 << ".\".fmt\n  set title "
       << output::gnuplot_string(title.str()) << "\n"
       << "  set ylabel \"duty [% of command window]\"\n"
       << "  plot \"curves.csv\" using 1:" << c
       << " with lines lw 3 title \"designed\", \"\" using 1:" << c + 1
       << " with lines lw 1 dt 2 title \"realised, local rule\", \"\" using 1:" << c + 2
       << " with lines lw 1 title \"realised, least squares\"\n";
  }
  gp << "  unset output\n}\n";
  return gp.str();
}

}  // namespace

bool write_design_figures(const Design& d, const DesignResult& r, const std::string& dir,
                          std::string& message) {
  // The figures use a grid no finer than 0.01 deg and at most ~6000 rows, whatever the design grid.
  Design coarse = d;
  coarse.grid_step_deg =
      std::max(d.grid_step_deg, (d.header.input_max_deg - d.header.input_min_deg) / 6000.0);
  const std::vector<double> grid = design_grid(coarse);
  output::write_file(dir + "/membership.csv", membership_data(d, grid));
  output::write_file(dir + "/curves.csv", curve_data(d, r, grid));
  output::write_file(dir + "/plot.gp", script(d, r));
  return output::render_plots(dir, "plot.gp", message);
}

}  // namespace design

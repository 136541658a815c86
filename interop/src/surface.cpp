// surface.cpp — control curves and surfaces through gnuplot.
#include "bicopter/interop/surface.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "bicopter/interop/evaluate.hpp"
#include "bicopter/output/directory_output.hpp"
#include "bicopter/output/gnuplot.hpp"
#include "bicopter/output/location.hpp"

namespace bicopter::interop {

namespace {

double axis_value(const InputVariable& in, int k, int n) {
  return in.min + (in.max - in.min) * k / (n - 1);
}

}  // namespace

std::optional<Diagnostic> plot_surfaces(const Model& m, const SurfaceOptions& opt) {
  if (m.inputs.empty() || m.outputs.empty()) return Diagnostic{{"", 0, 0}, "nothing to plot"};
  for (const auto& in : m.inputs) {
    if (!std::isfinite(in.min) || !std::isfinite(in.max)) {
      return Diagnostic{{"", 0, 0}, "input '" + in.name + "' needs a finite range to be plotted"};
    }
  }
  auto ev_r = Evaluator::create(m);
  if (!ev_r) return ev_r.error;
  Evaluator& ev = *ev_r.value;
  std::optional<output::DirectoryOutput> dir;
  try {
    dir.emplace(opt.out_dir);
  } catch (const output::LocationError& e) {
    return Diagnostic{{e.path(), 0, 0}, e.reason()};
  }
  const int n = opt.resolution;
  const bool two = m.inputs.size() >= 2;
  std::vector<double> x(m.inputs.size());
  for (std::size_t i = 0; i < m.inputs.size(); ++i) x[i] = (m.inputs[i].min + m.inputs[i].max) / 2;
  std::vector<std::ostringstream> dat(m.outputs.size());
  for (int a = 0; a < n; ++a) {
    x[0] = axis_value(m.inputs[0], a, n);
    for (int b = 0; b < (two ? n : 1); ++b) {
      if (two) x[1] = axis_value(m.inputs[1], b, n);
      ev.restart();
      const auto y = ev.evaluate(x);
      for (std::size_t o = 0; o < y.size(); ++o) {
        char line[128];
        if (two)
          std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", x[0], x[1], y[o]);
        else
          std::snprintf(line, sizeof line, "%.17g %.17g\n", x[0], y[o]);
        dat[o] << line;
      }
    }
    if (two) {
      for (auto& d : dat) d << "\n";
    }
  }
  // The script names its files relative to the directory gnuplot runs in: no path in it.
  for (std::size_t o = 0; o < m.outputs.size(); ++o) {
    const std::string base = output::safe_component(m.outputs[o].name);
    output::write_file(dir->file(base + ".dat"), dat[o].str());
    std::ostringstream gp;
    gp << "set datafile missing 'nan'\nset grid\n"
       << "set title " << output::gnuplot_string(m.name + ": " + m.outputs[o].name)
       << " noenhanced\n"
       << "set xlabel " << output::gnuplot_string(m.inputs[0].name) << " noenhanced\n";
    std::string plot;
    if (two) {
      gp << "set ylabel " << output::gnuplot_string(m.inputs[1].name) << " noenhanced\n"
         << "set zlabel " << output::gnuplot_string(m.outputs[o].name) << " noenhanced\n"
         << "set pm3d\nset hidden3d\nset view 60,30\n";
      plot = "splot " + output::gnuplot_string(base + ".dat") + " using 1:2:3 with pm3d notitle\n";
    } else {
      gp << "set ylabel " << output::gnuplot_string(m.outputs[o].name) << " noenhanced\n";
      plot =
          "plot " + output::gnuplot_string(base + ".dat") + " using 1:2 with lines lw 2 notitle\n";
    }
    gp << "set terminal pngcairo size 900,650\nset output " << output::gnuplot_string(base + ".png")
       << "\n"
       << plot << "set terminal svg size 900,650\nset output "
       << output::gnuplot_string(base + ".svg") << "\n"
       << plot << "unset output\n";
    output::write_file(dir->file(base + ".gp"), gp.str());
    std::string missing;
    if (!output::render_plots(dir->path(), base + ".gp", missing, opt.gnuplot))
      return Diagnostic{{"", 0, 0}, missing + "; nothing written"};
  }
  try {
    dir->commit();
  } catch (const output::LocationError& e) {
    return Diagnostic{{e.path(), 0, 0}, e.reason()};
  }
  return std::nullopt;
}

}  // namespace bicopter::interop

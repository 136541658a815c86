// surface.cpp — control curves and surfaces through gnuplot.
#include "bicopter/interop/surface.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "bicopter/interop/evaluate.hpp"

namespace bicopter::interop {

namespace {

std::string file_name(const std::string& s) {
  std::string r;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    r += ok ? c : '_';
  }
  return r.empty() ? "output" : r;
}

std::string quoted(const std::string& s) {
  std::string r = "'";
  for (char c : s) {
    if (c == '\'')
      r += "''";
    else
      r += c;
  }
  return r + "'";
}

double axis_value(const InputVariable& in, int k, int n) {
  return in.min + (in.max - in.min) * k / (n - 1);
}

}  // namespace

std::optional<Diagnostic> plot_surfaces(const Model& m, const SurfaceOptions& opt) {
  namespace fs = std::filesystem;
  if (m.inputs.empty() || m.outputs.empty()) return Diagnostic{"", 0, 0, "nothing to plot"};
  for (const auto& in : m.inputs) {
    if (!std::isfinite(in.min) || !std::isfinite(in.max)) {
      return Diagnostic{"", 0, 0, "input '" + in.name + "' needs a finite range to be plotted"};
    }
  }
  auto ev_r = Evaluator::create(m);
  if (!ev_r) return ev_r.error;
  Evaluator& ev = *ev_r.value;
  std::error_code ec;
  fs::create_directories(opt.out_dir, ec);
  if (ec) return Diagnostic{opt.out_dir, 0, 0, "cannot create directory: " + ec.message()};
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
  for (std::size_t o = 0; o < m.outputs.size(); ++o) {
    const std::string base = (fs::path(opt.out_dir) / file_name(m.outputs[o].name)).string();
    if (auto e = write_text_file(base + ".dat", dat[o].str())) return e;
    std::ostringstream gp;
    gp << "set datafile missing 'nan'\nset grid\n"
       << "set title " << quoted(m.name + ": " + m.outputs[o].name) << " noenhanced\n"
       << "set xlabel " << quoted(m.inputs[0].name) << " noenhanced\n";
    std::string plot;
    if (two) {
      gp << "set ylabel " << quoted(m.inputs[1].name) << " noenhanced\n"
         << "set zlabel " << quoted(m.outputs[o].name) << " noenhanced\n"
         << "set pm3d\nset hidden3d\nset view 60,30\n";
      plot = "splot " + quoted(base + ".dat") + " using 1:2:3 with pm3d notitle\n";
    } else {
      gp << "set ylabel " << quoted(m.outputs[o].name) << " noenhanced\n";
      plot = "plot " + quoted(base + ".dat") + " using 1:2 with lines lw 2 notitle\n";
    }
    gp << "set terminal pngcairo size 900,650\nset output " << quoted(base + ".png") << "\n"
       << plot << "set terminal svg size 900,650\nset output " << quoted(base + ".svg") << "\n"
       << plot << "unset output\n";
    if (auto e = write_text_file(base + ".gp", gp.str())) return e;
    const std::string cmd = opt.gnuplot + " " + quoted(base + ".gp") + " 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      return Diagnostic{base + ".gp", 0, 0, "gnuplot failed (is gnuplot installed?)"};
    }
  }
  return std::nullopt;
}

}  // namespace bicopter::interop

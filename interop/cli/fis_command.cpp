// fis_command.cpp — see fis_command.hpp.
#include "fis_command.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "bicopter/interop/codegen.hpp"
#include "bicopter/interop/evaluate.hpp"
#include "bicopter/interop/fld.hpp"
#include "bicopter/interop/model.hpp"
#include "bicopter/interop/surface.hpp"
#include "bicopter/output/interrupt.hpp"
#include "bicopter/output/tool.hpp"

namespace bicopter::interop {

namespace {

struct Options {
  std::string model, data, in, out, name_space, type = "double";
  int decimals = 9;
  int values = 1024;
  int resolution = 101;
};

// The largest --values grid: a million rows print as about 30 MB of FLD, ample for a surface
// or a conformance check, and bounded (the grid is built in memory before it is printed).
constexpr int kMaxGridValues = 1000000;

[[noreturn]] void fail(const Diagnostic& d) {
  std::fprintf(stderr, "%s\n", d.format().c_str());
  throw CLI::RuntimeError(2);
}

Model load(const std::string& path) {
  auto m = read_model_file(path);
  if (!m) fail(m.error);
  return std::move(*m.value);
}

Evaluator evaluator(const Model& m, const std::string& path) {
  auto ev = Evaluator::create(m);
  if (!ev) {
    Diagnostic d = ev.error;
    d.place.file = path;
    fail(d);
  }
  return std::move(*ev.value);
}

// fuzzylite's -values N -scope AllVariables grid, last input fastest.
std::vector<std::vector<double>> grid(const Model& m, int values) {
  const std::size_t n = m.inputs.size();
  std::vector<std::vector<double>> rows;
  if (n == 0) return rows;
  const int resolution = static_cast<int>(std::floor(
                             std::pow(static_cast<double>(values), 1.0 / static_cast<double>(n)))) -
                         1;
  const int steps = resolution < 1 ? 1 : resolution;
  std::vector<int> k(n, 0);
  for (;;) {
    std::vector<double> row(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& in = m.inputs[i];
      row[i] = in.min + k[i] * (in.max - in.min) / steps;
    }
    rows.push_back(row);
    std::size_t i = n;
    while (i > 0) {
      --i;
      if (++k[i] <= steps) break;
      k[i] = 0;
      if (i == 0) return rows;
    }
  }
}

void eval_command(const Options& o) {
  const Model m = load(o.model);
  Evaluator ev = evaluator(m, o.model);
  if (o.decimals < 0 || o.decimals > 17) fail({{"", 0, 0}, "--decimals must be in [0, 17]"});
  std::string out;
  for (std::size_t i = 0; i < m.inputs.size(); ++i) out += (i ? " " : "") + m.inputs[i].name;
  for (std::size_t i = 0; i < m.outputs.size(); ++i) {
    out += (i || !m.inputs.empty() ? " " : "") + m.outputs[i].name;
  }
  out += "\n";
  auto row = [&](const std::vector<double>& x) {
    const std::vector<double> y = ev.evaluate(x);
    std::string line;
    for (std::size_t i = 0; i < m.inputs.size(); ++i) {
      line += (i ? " " : "") + format_fld_value(x[i], o.decimals);
    }
    for (std::size_t i = 0; i < y.size(); ++i) {
      line += (i || !m.inputs.empty() ? " " : "") + format_fld_value(y[i], o.decimals);
    }
    out += line + "\n";
  };
  if (!o.data.empty()) {
    auto text = read_text_file(o.data);
    if (!text) fail(text.error);
    auto data = read_fld(*text.value, o.data, m.inputs.size());
    if (!data) fail(data.error);
    for (const auto& r : data.value->rows) {
      if (r.values.empty()) {
        out += "\n";
        continue;
      }
      row(std::vector<double>(r.values.begin(),
                              r.values.begin() + static_cast<std::ptrdiff_t>(m.inputs.size())));
    }
  } else {
    for (const auto& x : grid(m, o.values)) row(x);
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  std::fflush(stdout);
}

void convert_command(const Options& o) {
  output::stop_on_signals();
  const Model m = load(o.in);
  if (auto e = write_model_file(m, o.out)) fail(*e);
}

void codegen_command(const Options& o) {
  output::stop_on_signals();
  const Model m = load(o.model);
  CodegenOptions c;
  c.name_space = o.name_space;
  c.type = o.type;
  c.source = o.model;
  auto text = generate_header(m, c);
  if (!text) {
    Diagnostic d = text.error;
    if (d.place.file.empty()) d.place.file = o.model;
    fail(d);
  }
  if (auto e = write_text_file(o.out, *text.value)) fail(*e);
}

void surface_command(const Options& o) {
  output::stop_on_signals();
  const Model m = load(o.model);
  SurfaceOptions s;
  s.out_dir = o.out;
  s.resolution = o.resolution;
  std::optional<Diagnostic> e;
  try {
    e = plot_surfaces(m, s);
  } catch (const output::ToolError& t) {
    std::fprintf(stderr, "bicopter: error: %s\nnothing was replaced\n", t.what());
    throw CLI::RuntimeError(1);
  } catch (const std::runtime_error& t) {
    std::fprintf(stderr, "bicopter: internal error: %s\n", t.what());
    throw CLI::RuntimeError(1);
  }
  if (e) {
    Diagnostic d = *e;
    if (d.place.file.empty()) d.place.file = o.model;
    fail(d);
  }
}

}  // namespace

CLI::App* add_fis_command(CLI::App& parent) {
  auto o = std::make_shared<Options>();
  CLI::App* fis = parent.add_subcommand(
      "fis", "Fuzzy models as files: evaluate, convert FLL <-> FIS, plot, generate C++.");
  fis->require_subcommand(1);

  CLI::App* eval = fis->add_subcommand(
      "eval",
      "Evaluate MODEL (.fll or .fis) on the input rows of an FLD file, as `fuzzylite -i "
      "MODEL -of fld -d INPUTS.fld` does; prints FLD to stdout.");
  eval->add_option("model", o->model, "model file (.fll or .fis)")->required();
  eval->add_option("--data,-d", o->data, "FLD file of inputs (the first columns of each row)");
  eval->add_option("--values", o->values,
                   "without --data: evaluate a grid of about N points (fuzzylite -values N "
                   "-scope AllVariables), 1 to " +
                       std::to_string(kMaxGridValues) + " (default 1024)")
      ->check(CLI::Range(1, kMaxGridValues));
  eval->add_option("--decimals", o->decimals, "decimals of the values (default 9)");
  eval->callback([o] { eval_command(*o); });

  CLI::App* convert =
      fis->add_subcommand("convert", "Convert IN to OUT (formats by extension: .fll, .fis).");
  convert->add_option("in", o->in, "input model")->required();
  convert->add_option("out", o->out, "output model (written only if the conversion succeeds)")
      ->required();
  convert->callback([o] { convert_command(*o); });

  CLI::App* surface = fis->add_subcommand(
      "surface",
      "Plot each output's control curve (1 input) or surface (first 2 inputs) with "
      "gnuplot as PNG and SVG.");
  surface->add_option("model", o->model, "model file")->required();
  surface
      ->add_option("--out", o->out,
                   "output directory (created, or replaced only if bicopter wrote it)")
      ->required();
  surface->add_option("--resolution", o->resolution, "points per axis (default 101)")
      ->check(CLI::Range(2, 2001));
  surface->callback([o] { surface_command(*o); });

  CLI::App* codegen = fis->add_subcommand(
      "codegen",
      "Write a self-contained C++17 header that builds MODEL as a tsk::Engine from "
      "constants (no parsing at run time).");
  codegen->add_option("model", o->model, "model file")->required();
  codegen->add_option("--out", o->out, "header to write")->required();
  codegen->add_option("--namespace", o->name_space, "namespace (default: from the model name)");
  codegen
      ->add_option("--type", o->type,
                   "value type: double, float or q16_16 (fixed point, for targets without an "
                   "FPU; constants as raw integers, plus a constexpr make())")
      ->check(CLI::IsMember({"double", "float", "q16_16"}));
  codegen->callback([o] { codegen_command(*o); });
  return fis;
}

}  // namespace bicopter::interop

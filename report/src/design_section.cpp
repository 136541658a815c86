#include "bicopter/report/design_section.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "design/bench_design.hpp"
#include "design/design.hpp"

namespace bicopter {

namespace {

namespace fs = std::filesystem;

std::string pct(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", x);
  return buf;
}

// gnuplot's SVG without its XML prologue, so it can sit inline in HTML.
std::string inline_svg(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const std::size_t start = text.find("<svg");
  return start == std::string::npos ? "" : text.substr(start);
}

// What the rules carry besides the curve: nothing in the paper's form.
std::string common_terms(const design::Design& d) {
  const design::RotorDesign &r1 = d.rotor[0], &r2 = d.rotor[1];
  if (r1.rate_pct_per_deg_s == 0.0 && r2.rate_pct_per_deg_s == 0.0 &&
      r1.integral_pct_per_deg_s == 0.0 && r2.integral_pct_per_deg_s == 0.0)
    return "No rate or integral term: the paper's form.";
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "Every rule also carries the same rate term (%g and %g %%/(deg/s)) and integral "
                "term (%g and %g %%/(deg·s)) on rotors 1 and 2: the project's addition, which "
                "leaves the curve unchanged.",
                r1.rate_pct_per_deg_s, r2.rate_pct_per_deg_s, r1.integral_pct_per_deg_s,
                r2.integral_pct_per_deg_s);
  return buf;
}

}  // namespace

bool add_design_section(Document& doc, const DesignSectionSpec& spec,
                        const std::string& scratch_dir, std::string& message) {
  const std::string& label = spec.label;
  const design::Design d =
      design::for_thrust_ratio(design::load_design(spec.design_file), spec.thrust_ratio);
  const design::DesignResult r = design::run_design(d);
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.4g", spec.thrust_ratio);
  doc.heading(2, "The design of " + spec.title + " (paper Figures 8–10)");
  doc.paragraph("Designed by control curves from `" + spec.design_file +
                "` for this bench (fit: " + design::to_string(d.fit) +
                "; rationale in docs/design.md), as `bicopter infer` designs its candidates: "
                "rotor 2 has " +
                ratio +
                " of rotor 1's thrust here, and its curve and terms are scaled to compensate. " +
                std::to_string(d.header.rules.size()) +
                " membership functions on e, one rule per term and rotor with a linear "
                "consequent, the consequents computed from each rotor's curve. " +
                common_terms(d) +
                " The gap is between the realised TSK curve and the designed one, over the "
                "input range.");
  std::vector<std::vector<std::string>> rows;
  for (int j = 0; j < 2; ++j) {
    rows.push_back(
        {"rotor " + std::to_string(j + 1),
         pct(r.local_gap[j].rms_pct) + " / " + pct(r.local_gap[j].max_pct),
         pct(r.least_squares_gap[j].rms_pct) + " / " + pct(r.least_squares_gap[j].max_pct)});
  }
  doc.table({"curve", "local rule: RMS / max gap", "least squares: RMS / max gap"}, rows);
  const bool rendered = design::write_design_figures(d, r, scratch_dir, message);
  if (!rendered) return false;
  const fs::path dir(scratch_dir);
  doc.figure("membership functions of e (Figure 8)", inline_svg(dir / "membership.svg"),
             "figures/" + label + "_design_membership.svg");
  for (int j = 1; j <= 2; ++j) {
    const std::string n = std::to_string(j);
    doc.figure("rotor " + n + ": designed and realised control curves (Figure " +
                   std::to_string(8 + j) + ")",
               inline_svg(dir / ("curve_rotor" + n + ".svg")),
               "figures/" + label + "_design_curve_rotor" + n + ".svg");
  }
  return true;
}

}  // namespace bicopter

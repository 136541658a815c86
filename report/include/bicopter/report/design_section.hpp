// bicopter/report/design_section.hpp — the report's section on the controller's design (the paper's
// Figures 8–10): when the TSK model `<name>.toml` has its design file `<name>.design.toml` beside
// it, the design is rerun and its membership layout and control curves are shown with the gaps.
#ifndef BICOPTER_REPORT_DESIGN_SECTION_HPP
#define BICOPTER_REPORT_DESIGN_SECTION_HPP

#include <string>

#include "bicopter/report/document.hpp"

namespace bicopter {

/// What a design section shows: the design file drawn for a bench whose rotor 2 has
/// `thrust_ratio` of rotor 1's thrust (design/bench_design.hpp), titled `title`; the figures'
/// names start with `label`.
struct DesignSectionSpec {
  std::string design_file, title, label;
  double thrust_ratio = 0.95;
};

/// Adds the section, rendering the figures in `scratch_dir` (an existing directory); returns
/// false with a message when gnuplot is missing (the section then has no figures).
bool add_design_section(Document& doc, const DesignSectionSpec& spec,
                        const std::string& scratch_dir, std::string& message);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_DESIGN_SECTION_HPP

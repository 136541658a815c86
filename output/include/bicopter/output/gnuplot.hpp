// bicopter/output/gnuplot.hpp — gnuplot scripts that cannot run commands, and running them.
#ifndef BICOPTER_OUTPUT_GNUPLOT_HPP
#define BICOPTER_OUTPUT_GNUPLOT_HPP

#include <string>
#include <string_view>

namespace bicopter::output {

/// `text` as a gnuplot single-quoted string: gnuplot does no backquote (shell) or macro
/// substitution inside single quotes. ' becomes ’ (a doubled '' would end the string when it
/// comes first) and control characters become spaces, so the literal stays on its line.
std::string gnuplot_string(std::string_view text);

/// A script that draws figures from CSV files with a header line (columns named by it) as PNG
/// and SVG, 1000×700: the `comment` line, the settings, then `body` once per format inside
/// `do for [fmt in "png svg"]` with the terminal set (body names its outputs "<name>.".fmt).
std::string gnuplot_csv_figures(std::string_view comment, std::string_view body);

/// Runs `gnuplot SCRIPT` inside `dir` (SCRIPT relative to it; `program` found on PATH).
/// Returns false with `message` when gnuplot is not installed (the caller decides whether that
/// is a warning); throws ToolError when it ran and failed or hung (killed after the limit).
bool render_plots(const std::string& dir, const std::string& script, std::string& message,
                  const std::string& program = "gnuplot");

}  // namespace bicopter::output

#endif  // BICOPTER_OUTPUT_GNUPLOT_HPP

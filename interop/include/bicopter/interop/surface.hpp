// bicopter/interop/surface.hpp — control curves and surfaces with gnuplot (PNG and SVG).
#ifndef BICOPTER_INTEROP_SURFACE_HPP
#define BICOPTER_INTEROP_SURFACE_HPP

#include <optional>
#include <string>

#include "bicopter/interop/model.hpp"

namespace bicopter::interop {

struct SurfaceOptions {
  std::string out_dir;
  int resolution = 101;  ///< points per input axis
  std::string gnuplot = "gnuplot";
};

/// For every output: a curve (1 input) or a surface over the first two inputs (the others at
/// the middle of their ranges), written to <out_dir>/<output>.{dat,gp,png,svg}. out_dir is an
/// output directory (bicopter/output/directory_output.hpp): created, or replaced only if
/// bicopter wrote it, when every plot is drawn. Throws bicopter::output::ToolError when gnuplot
/// fails.
std::optional<Diagnostic> plot_surfaces(const Model& m, const SurfaceOptions& options);

}  // namespace bicopter::interop

#endif  // BICOPTER_INTEROP_SURFACE_HPP

// infer/report.hpp — what an inference found, as text: the report (markdown) and the bench
// file's per-key sources.
#ifndef INFER_REPORT_HPP
#define INFER_REPORT_HPP

#include <map>
#include <string>

#include "infer/infer.hpp"

namespace infer {

/// report.md: the command, the method, the parameters (start, inferred, σ, prior, source), the
/// residual of every figure at the start bench and the inferred one (target, got, residual %,
/// role, within its tolerance), the identifiability table and the one-at-a-time profile.
std::string report_markdown(const Problem& p, const Options& o, const Inference& r,
                            const std::string& command_line);

/// For the bench file: each inferred key → "inferred: value ± σ; prior [lo, hi]: source".
std::map<std::string, std::string> bench_sources(const Problem& p, const Inference& r);

/// "n of m calibration figures within 10 %, k of l validation figures within 20 %".
std::string summary_line(const Inference& r);

}  // namespace infer

#endif  // INFER_REPORT_HPP

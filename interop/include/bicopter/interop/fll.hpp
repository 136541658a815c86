// bicopter/interop/fll.hpp — fuzzylite's FLL: reader and writer.
#ifndef BICOPTER_INTEROP_FLL_HPP
#define BICOPTER_INTEROP_FLL_HPP

#include <string>

#include "bicopter/interop/model.hpp"

namespace bicopter::interop {

/// Parses FLL text; `file` names it in diagnostics. Unsupported features are errors.
Expected<Model> read_fll(const std::string& text, const std::string& file = "<fll>");
/// FLL text at full precision (reads back to the same model).
Expected<std::string> write_fll(const Model& m);

}  // namespace bicopter::interop

#endif  // BICOPTER_INTEROP_FLL_HPP

// bicopter/interop/codegen.hpp — a Model as a self-contained C++ header for the tsk library.
#ifndef BICOPTER_INTEROP_CODEGEN_HPP
#define BICOPTER_INTEROP_CODEGEN_HPP

#include <string>

#include "bicopter/interop/model.hpp"

namespace bicopter::interop {

struct CodegenOptions {
  std::string name_space;       ///< default: the model name as an identifier
  std::string type = "double";  ///< "double", "float" or "q16_16" (tsk::q16_16 fixed point)
  std::string source;           ///< named in the header comment
};

/// The header defines namespace <ns> with `using Engine = tsk::Engine<T, ...>` of exactly the
/// model's capacities, the variable names, and `tsk::Status build(Engine&)` which makes the
/// builder calls with literal constants and validates (no parsing at run time). For q16_16 the
/// constants are raw Q16.16 integers, build() is constexpr and `Engine make()` returns the
/// engine built at compile time; a model value beyond ±32767.99998 is an error.
Expected<std::string> generate_header(const Model& m, const CodegenOptions& options);

}  // namespace bicopter::interop

#endif  // BICOPTER_INTEROP_CODEGEN_HPP

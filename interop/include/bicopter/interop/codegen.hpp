// bicopter/interop/codegen.hpp — a Model as a self-contained C++ header for the tsk library.
#ifndef BICOPTER_INTEROP_CODEGEN_HPP
#define BICOPTER_INTEROP_CODEGEN_HPP

#include <string>

#include "bicopter/interop/model.hpp"

namespace bicopter::interop {

/// What the header defines: a tsk::Engine builder for any model, or the firmware's model form
/// (firmware/core/tsk_model.hpp, fw::BasicTskModel) for a model in the firmware's layout.
enum class HeaderForm { Engine, Firmware };

struct CodegenOptions {
  HeaderForm form = HeaderForm::Engine;
  std::string name_space;       ///< Engine: default the model name as an identifier
  std::string type = "double";  ///< "double", "float" or "q16_16" (Firmware: float or q16_16)
  std::string source;           ///< named in the header comment (Firmware: its first lines)
  std::string symbol;           ///< Firmware: the constant's name, e.g. kPaperTskModel
  std::string guard;            ///< Firmware: the include guard
};

/// The header defines namespace <ns> with `using Engine = tsk::Engine<T, ...>` of exactly the
/// model's capacities, the variable names, and `tsk::Status build(Engine&)` which makes the
/// builder calls with literal constants and validates (no parsing at run time). For q16_16 the
/// constants are raw Q16.16 integers, build() is constexpr and `Engine make()` returns the
/// engine built at compile time; a model value beyond ±32767.99998 is an error.
///
/// HeaderForm::Firmware defines `inline constexpr fw::TskModel <symbol>` (float) or
/// `fw::BasicTskModel<tsk::q16_16>` (raw Q16.16 constants, fw::q16(raw)). The model must be in
/// the firmware's layout: inputs e [, de [, ie]] with e's range [-x, x] (the firmware clamps e
/// into it), 15 terms on e forming an ordered partition (left shoulder, triangles between
/// neighbouring peaks, right shoulder; a shoulder closed beyond the range counts as open), one
/// rule per term concluding on both outputs with Constant or Linear terms; Model::signals
/// become the firmware's rate filter and integral settings.
Expected<std::string> generate_header(const Model& m, const CodegenOptions& options);

/// A float literal of the firmware form (9 significant digits, reads back as float(x)): "1.5f".
std::string float_literal(double x);

/// The firmware form's symbol and guard from the header's file name: "paper_tsk_model.hpp" →
/// kPaperTskModel and FW_CORE_MODELS_PAPER_TSK_MODEL_HPP.
void name_firmware_header(const std::string& header_path, CodegenOptions& options);

}  // namespace bicopter::interop

#endif  // BICOPTER_INTEROP_CODEGEN_HPP

// bicopter/interop/fis.hpp — MATLAB/Octave FIS (Sugeno): reader and writer.
//
// Mapping (that of fuzzylite's FisImporter): AndMethod min|prod -> conjunction Minimum |
// AlgebraicProduct; OrMethod max|probor -> disjunction Maximum | AlgebraicSum; ImpMethod
// likewise; AggMethod sum -> none (every fired rule is summed, as fuzzylite does for TS),
// max -> Maximum, probor -> AlgebraicSum (fuzzylite ignores it for TS; Octave does not, see
// interop/README.md); DefuzzMethod wtaver|wtsum -> WeightedAverage | WeightedSum.
// MFs: trimf, trapmf, gaussmf [sigma c], gbellmf [a b c], sigmf [a c], smf, zmf, pimf,
// and fuzzylite's rampmf, rectmf; outputs constant [c] and linear [a1 .. an b].
#ifndef BICOPTER_INTEROP_FIS_HPP
#define BICOPTER_INTEROP_FIS_HPP

#include <string>

#include "bicopter/interop/model.hpp"

namespace bicopter::interop {

Expected<Model> read_fis(const std::string& text, const std::string& file = "<fis>");
/// FIS text readable by Octave's readfis (Version=2.0, keys in its order), full precision.
Expected<std::string> write_fis(const Model& m);

}  // namespace bicopter::interop

#endif  // BICOPTER_INTEROP_FIS_HPP

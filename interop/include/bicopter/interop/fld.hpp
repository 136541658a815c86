// bicopter/interop/fld.hpp — fuzzylite's FLD datasets: reading input rows, writing results.
#ifndef BICOPTER_INTEROP_FLD_HPP
#define BICOPTER_INTEROP_FLD_HPP

#include <string>
#include <vector>

#include "bicopter/interop/model.hpp"

namespace bicopter::interop {

struct FldRow {
  std::vector<double> values;  ///< empty for a blank line (copied through)
  int line = 0;
};

struct FldData {
  std::vector<std::string> header;  ///< empty if the first line holds numbers
  std::vector<FldRow> rows;
};

/// Reads an FLD file as fuzzylite does: '#' lines skipped, blank lines kept, the first line is
/// a header if it does not parse as numbers. Every row must hold at least `min_columns` numbers.
Expected<FldData> read_fld(const std::string& text, const std::string& file,
                           std::size_t min_columns);

/// One FLD value: fixed `decimals` places, or nan / inf / -inf.
std::string format_fld_value(double x, int decimals);

}  // namespace bicopter::interop

#endif  // BICOPTER_INTEROP_FLD_HPP

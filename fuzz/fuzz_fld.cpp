// libFuzzer target: the FLD reader. The first byte picks the number of required columns.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "bicopter/interop/fld.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t columns = data[0] % 5;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  auto d = bicopter::interop::read_fld(text, "fuzz.fld", columns);
  if (!d) {
    fuzz::check_diagnostic(d.error);
    return 0;
  }
  for (const auto& r : d.value->rows) {
    if (!r.values.empty() && r.values.size() < columns) fuzz::fail("short row accepted", "");
    for (double v : r.values) (void)bicopter::interop::format_fld_value(v, 9);
  }
  return 0;
}

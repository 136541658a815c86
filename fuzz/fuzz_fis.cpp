// libFuzzer target: the FIS reader (and, for accepted inputs, writers and evaluation).
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto m = bicopter::interop::read_fis(text, "fuzz.fis");
  if (!m) {
    fuzz::check_diagnostic(m.error);
    return 0;
  }
  fuzz::check_model(*m.value, bicopter::interop::Format::Fis);
  return 0;
}

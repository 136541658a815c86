// libFuzzer target: the scenario and bench TOML loaders. Every input either loads (and its
// resolved configuration serialises) or is rejected with InputError diagnostics that name a
// place; any other exception, crash or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "bicopter/diagnostic.hpp"
#include "sim/scenario.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "property violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

void check_diagnostics(const bicopter::InputError& e) {
  if (e.diagnostics().empty()) fail("InputError without diagnostics", e.what());
  for (const bicopter::Diagnostic& d : e.diagnostics()) {
    if (d.message.empty() || d.place.line < 1 || d.place.column < 1)
      fail("bad diagnostic", d.format());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sim::Scenario s = sim::load_scenario_text(text, "fuzz.toml");
    if (sim::resolved_config(s.config).dump().empty()) fail("empty resolved config", text);
  } catch (const bicopter::InputError& e) {
    check_diagnostics(e);
  }
  try {
    sim::SimConfig c;
    (void)sim::load_bench_text(text, "fuzz.toml", c);
  } catch (const bicopter::InputError& e) {
    check_diagnostics(e);
  }
  return 0;
}

#include "bicopter/report/exit_code.hpp"

#include <cstdio>

#include "bicopter/diagnostic.hpp"
#include "bicopter/output/location.hpp"
#include "bicopter/output/tool.hpp"
#include "bicopter/print_diagnostics.hpp"

namespace bicopter {

int exit_code_of(const std::function<void()>& work) {
  try {
    work();
    return 0;
  } catch (const bicopter::InputError& e) {
    bicopter::print_diagnostics(e);
    return 2;
  } catch (const output::LocationError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const output::ToolError& e) {
    std::fprintf(stderr, "bicopter: error: %s\nnothing was replaced\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bicopter: internal error: %s\n", e.what());
    return 1;
  }
}

}  // namespace bicopter

#include "sim/issue.hpp"

#include <cmath>
#include <sstream>

namespace sim {

void check_range(Issues& issues, const std::string& key, double value, double lo, double hi,
                 const char* unit) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  std::ostringstream s;
  s.precision(10);
  s << "must be in [" << lo << ", " << hi << "]" << (unit[0] != '\0' ? " " : "") << unit << ", got "
    << value;
  issues.push_back({key, s.str()});
}

}  // namespace sim

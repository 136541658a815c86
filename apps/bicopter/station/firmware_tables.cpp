#include "station/firmware_tables.hpp"

#include <cstdio>

#include "core/controller_kind.hpp"
#include "core/params.hpp"

namespace bicopter::station {

std::string params_json() {
  std::size_t count = 0;
  const fw::ParamInfo* table = fw::param_table(count);
  const fw::Params defaults;
  std::string out = "[";
  for (std::size_t i = 0; i < count; ++i) {
    char item[200];
    std::snprintf(item, sizeof item,
                  "%s{\"name\":\"%s\",\"default\":%g,\"min\":%g,\"max\":%g,\"disarmed_only\":%s}",
                  i ? "," : "", table[i].name, static_cast<double>(defaults.*table[i].field),
                  static_cast<double>(table[i].min), static_cast<double>(table[i].max),
                  table[i].disarmed_only ? "true" : "false");
    out += item;
  }
  return out + "]";
}

std::string controllers_json() {
  std::string out = "[";
  for (const fw::ControllerName& c : fw::kControllerNames) {
    char item[160];
    std::snprintf(item, sizeof item, "%s{\"ctrl\":%u,\"name\":\"%s\",\"label\":\"%s\"}",
                  out.size() > 1 ? "," : "", static_cast<unsigned>(c.kind), c.name, c.label);
    out += item;
  }
  return out + "]";
}

}  // namespace bicopter::station

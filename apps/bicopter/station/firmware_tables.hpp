// station/firmware_tables.hpp — the firmware's own tables as JSON for the page, so the page
// shows what the firmware it talks to holds and never a copy of its own.
#ifndef BICOPTER_STATION_FIRMWARE_TABLES_HPP
#define BICOPTER_STATION_FIRMWARE_TABLES_HPP

#include <string>

namespace bicopter::station {

/// Every parameter of fw::param_table: name, default, range, whether disarmed only.
std::string params_json();
/// Every law of fw::kControllerNames, in `ctrl` order: [{"ctrl":0,"name":"tsk","label":"TSK"},…].
std::string controllers_json();

}  // namespace bicopter::station

#endif  // BICOPTER_STATION_FIRMWARE_TABLES_HPP

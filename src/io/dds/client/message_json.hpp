#pragma once
// Inside io/dds: each message type teleopd uses as one line of JSON, fields in the .msg order.

#include <string>

#include "diagnostic_msgs.h"
#include "geometry_msgs.h"
#include "sensor_msgs.h"
#include "teleop_msgs.h"

namespace teleop::io::dds::detail {

[[nodiscard]] std::string to_json(const geometry_msgs_msg_dds__PoseStamped_& m);
[[nodiscard]] std::string to_json(const geometry_msgs_msg_dds__WrenchStamped_& m);
[[nodiscard]] std::string to_json(const sensor_msgs_msg_dds__JointState_& m);
[[nodiscard]] std::string to_json(const sensor_msgs_msg_dds__Joy_& m);
[[nodiscard]] std::string to_json(const diagnostic_msgs_msg_dds__DiagnosticArray_& m);
[[nodiscard]] std::string to_json(const teleop_msgs_msg_dds__Command_& m);
[[nodiscard]] std::string to_json(const teleop_msgs_msg_dds__CommandResult_& m);

}  // namespace teleop::io::dds::detail

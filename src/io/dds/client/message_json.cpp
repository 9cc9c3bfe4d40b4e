#include "message_json.hpp"

#include <cstdint>
#include <cstdio>
#include <utility>

namespace teleop::io::dds::detail {
namespace {

class Json {
 public:
  Json& key(const char* k) {
    if (!first_) out_ += ',';
    first_ = false;
    string(k);
    out_ += ':';
    return *this;
  }
  Json& number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    out_ += (buf[0] == 'n' || buf[0] == 'i' || buf[1] == 'i' || buf[1] == 'n') ? "null" : buf;
    return *this;
  }
  Json& integer(long long v) {
    out_ += std::to_string(v);
    return *this;
  }
  Json& id(std::uint64_t v) {
    out_ += std::to_string(v);
    return *this;
  }
  Json& boolean(bool v) {
    out_ += v ? "true" : "false";
    return *this;
  }
  Json& string(const char* s) {
    out_ += '"';
    for (const char* p = s != nullptr ? s : ""; *p != '\0'; ++p) {
      const auto c = static_cast<unsigned char>(*p);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += *p;
      } else if (c < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out_ += buf;
      } else {
        out_ += *p;
      }
    }
    out_ += '"';
    return *this;
  }
  Json& close(char c) {
    out_ += c;
    first_ = false;
    return *this;
  }
  // An element of an array: a comma before all but the first.
  Json& item() {
    if (!first_) out_ += ',';
    first_ = false;
    return *this;
  }
  Json& value_object() {  // an object as a key's value
    out_ += '{';
    first_ = true;
    return *this;
  }
  Json& value_array() {
    out_ += '[';
    first_ = true;
    return *this;
  }
  [[nodiscard]] std::string str() && { return std::move(out_); }

 private:
  std::string out_;
  bool first_{true};
};

void header(Json& j, const std_msgs_msg_dds__Header_& h) {
  j.key("header").value_object();
  j.key("stamp").value_object();
  j.key("sec").integer(h.stamp.sec).key("nanosec").integer(h.stamp.nanosec).close('}');
  j.key("frame_id").string(h.frame_id).close('}');
}

void xyz(Json& j, const char* name, double x, double y, double z) {
  j.key(name).value_object().key("x").number(x).key("y").number(y).key("z").number(z).close('}');
}

template <class Seq, class Put>
void array(Json& j, const char* name, const Seq& seq, Put put) {
  j.key(name).value_array();
  for (std::uint32_t i = 0; i < seq._length; ++i) put(j.item(), seq._buffer[i]);
  j.close(']');
}

}  // namespace

std::string to_json(const geometry_msgs_msg_dds__PoseStamped_& m) {
  Json j;
  j.value_object();
  header(j, m.header);
  j.key("pose").value_object();
  xyz(j, "position", m.pose.position.x, m.pose.position.y, m.pose.position.z);
  const auto& q = m.pose.orientation;
  j.key("orientation").value_object().key("x").number(q.x).key("y").number(q.y);
  j.key("z").number(q.z).key("w").number(q.w).close('}');
  j.close('}').close('}');
  return std::move(j).str();
}

std::string to_json(const geometry_msgs_msg_dds__WrenchStamped_& m) {
  Json j;
  j.value_object();
  header(j, m.header);
  j.key("wrench").value_object();
  xyz(j, "force", m.wrench.force.x, m.wrench.force.y, m.wrench.force.z);
  xyz(j, "torque", m.wrench.torque.x, m.wrench.torque.y, m.wrench.torque.z);
  j.close('}').close('}');
  return std::move(j).str();
}

std::string to_json(const sensor_msgs_msg_dds__JointState_& m) {
  Json j;
  j.value_object();
  header(j, m.header);
  array(j, "name", m.name, [](Json& e, const char* s) { e.string(s); });
  const auto num = [](Json& e, double v) { e.number(v); };
  array(j, "position", m.position, num);
  array(j, "velocity", m.velocity, num);
  array(j, "effort", m.effort, num);
  j.close('}');
  return std::move(j).str();
}

std::string to_json(const sensor_msgs_msg_dds__Joy_& m) {
  Json j;
  j.value_object();
  header(j, m.header);
  array(j, "axes", m.axes, [](Json& e, float v) { e.number(static_cast<double>(v)); });
  array(j, "buttons", m.buttons, [](Json& e, int32_t v) { e.integer(v); });
  j.close('}');
  return std::move(j).str();
}

std::string to_json(const diagnostic_msgs_msg_dds__DiagnosticArray_& m) {
  Json j;
  j.value_object();
  header(j, m.header);
  array(j, "status", m.status, [](Json& e, const diagnostic_msgs_msg_dds__DiagnosticStatus_& s) {
    e.value_object().key("level").integer(s.level).key("name").string(s.name);
    e.key("message").string(s.message).key("hardware_id").string(s.hardware_id);
    array(e, "values", s.values, [](Json& kv, const diagnostic_msgs_msg_dds__KeyValue_& v) {
      kv.value_object().key("key").string(v.key).key("value").string(v.value).close('}');
    });
    e.close('}');
  });
  j.close('}');
  return std::move(j).str();
}

std::string to_json(const teleop_msgs_msg_dds__Command_& m) {
  Json j;
  j.value_object().key("id").id(m.id).key("command").string(m.command);
  j.key("key").string(m.key).key("value").string(m.value).close('}');
  return std::move(j).str();
}

std::string to_json(const teleop_msgs_msg_dds__CommandResult_& m) {
  Json j;
  j.value_object().key("id").id(m.id).key("accepted").boolean(m.accepted);
  j.key("message").string(m.message).key("value").string(m.value).close('}');
  return std::move(j).str();
}

}  // namespace teleop::io::dds::detail

#include <array>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <teleop/hw/rig_sim/fault_schedule.hpp>

namespace teleop::hw::rigsim {

namespace {

constexpr std::array<std::pair<const char*, FaultKind>, 16> kKinds{{
    {"drop-reply", FaultKind::kDropReply},
    {"corrupt-crc", FaultKind::kCorruptCrc},
    {"late-reply", FaultKind::kLateReply},
    {"silent", FaultKind::kSilent},
    {"hw-error", FaultKind::kHardwareError},
    {"wrong-model", FaultKind::kWrongModel},
    {"drop-record", FaultKind::kDropRecord},
    {"duplicate-record", FaultKind::kDuplicateRecord},
    {"reorder-records", FaultKind::kReorderRecords},
    {"status-bits", FaultKind::kStatusBits},
    {"stop-streaming", FaultKind::kStopStreaming},
    {"hand-move", FaultKind::kHandMove},
    {"ft-reboot", FaultKind::kFtReboot},
    {"skip-sequence", FaultKind::kSkipSequence},
    {"torque-off", FaultKind::kTorqueOff},
    {"power-cycle", FaultKind::kPowerCycle},
}};

// States rather than events: they last until `for` runs out.
bool lasting(FaultKind k) {
  return k == FaultKind::kSilent || k == FaultKind::kWrongModel || k == FaultKind::kStatusBits ||
         k == FaultKind::kStopStreaming || k == FaultKind::kHandMove || k == FaultKind::kFtReboot;
}

double number(const std::string& spec, const std::string& key, const std::string& value) {
  try {
    std::size_t used = 0;
    const double v = std::stod(value, &used);
    if (used == value.size()) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("--fault " + spec + ": " + key + " is not a number (got " + value +
                              ")");
}

}  // namespace

const char* to_string(FaultKind kind) noexcept {
  for (const auto& [name, k] : kKinds) {
    if (k == kind) return name;
  }
  return "unknown";
}

void FaultSchedule::add(const std::string& spec) {
  const std::size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  Fault f;
  f.spec = spec;
  bool known = false;
  for (const auto& [n, k] : kKinds) {
    if (name == n) {
      f.kind = k;
      known = true;
    }
  }
  if (!known) {
    throw std::invalid_argument("--fault " + spec + ": unknown kind " + name +
                                " (rig-sim --help lists them)");
  }
  f.remaining = lasting(f.kind) ? -1 : 1;
  bool count_given = false;
  if (colon != std::string::npos) {
    std::stringstream rest(spec.substr(colon + 1));
    std::string item;
    while (std::getline(rest, item, ',')) {
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos) {
        throw std::invalid_argument("--fault " + spec + ": expected key=value, got " + item);
      }
      const std::string key = item.substr(0, eq);
      const std::string value = item.substr(eq + 1);
      if (key == "at") {
        f.at_s = number(spec, key, value);
      } else if (key == "for") {
        f.until_s = number(spec, key, value);  // made absolute below
      } else if (key == "count") {
        f.remaining = static_cast<long>(number(spec, key, value));
        count_given = true;
      } else if (key == "id") {
        f.id = static_cast<int>(number(spec, key, value));
      } else if (key == "bits") {
        f.bits = static_cast<std::uint32_t>(std::stoul(value, nullptr, 0));
      } else if (key == "model") {
        f.model = static_cast<int>(number(spec, key, value));
      } else if (key == "delay") {
        f.delay_s = number(spec, key, value);
      } else if (key == "angle") {
        f.angle_rad = number(spec, key, value);
      } else {
        throw std::invalid_argument("--fault " + spec + ": unknown key " + key);
      }
    }
  }
  if (f.kind == FaultKind::kHandMove && f.until_s == std::numeric_limits<double>::infinity()) {
    f.until_s = 1.0;  // a hand takes about a second over a small move
  }
  if (f.until_s != std::numeric_limits<double>::infinity()) {
    f.until_s += f.at_s;
    if (!count_given) f.remaining = -1;  // a window: every use inside it
  }
  if (f.remaining == 0) f.remaining = -1;  // count=0: unlimited
  faults_.push_back(f);
}

const Fault* FaultSchedule::peek(FaultKind kind, int id, double now_s) const noexcept {
  for (const Fault& f : faults_) {
    if (f.kind == kind && (f.id == 0 || f.id == id) && now_s >= f.at_s && now_s < f.until_s &&
        f.remaining != 0) {
      return &f;
    }
  }
  return nullptr;
}

Fault* FaultSchedule::take(FaultKind kind, int id, double now_s) noexcept {
  auto* f = const_cast<Fault*>(peek(kind, id, now_s));
  if (f == nullptr) return nullptr;
  if (f->remaining > 0) --f->remaining;
  ++f->applied;
  return f;
}

const char* fault_help() noexcept {
  return R"(Faults (--fault KIND[:key=value,...], repeatable):
  motors:  drop-reply, corrupt-crc (a burst: for=S), late-reply (delay=S), silent,
           hw-error (bits=0x20; only bits the motors' Shutdown enables, see --shutdown),
           wrong-model (model=N: what ping answers), torque-off (Torque Enable cleared behind
           the host's back: no alert, goals still taken, the drive off), power-cycle (the
           motor's supply drops: silent while it boots, then RAM at defaults, torque off)
  F/T:     drop-record, duplicate-record, reorder-records, status-bits (bits=0x80000000),
           stop-streaming, ft-reboot (for=S: the box restarts, then counts records from 1 and
           waits for a start request), skip-sequence (one record 1,000,000 ahead)
  by hand: hand-move (angle=RAD): turns the joint of motor id=N by RAD of joint angle
           (positive: the joint's positive direction) evenly over for=S (1), while its torque
           is off, as a hand does for teleop-calibrate direction
  keys:    at=S     start, seconds after rig-sim started (0)
           for=S    how long it lasts (every packet or record inside the window)
           count=N  how many packets or records it hits (1 for events; 0 = unlimited)
           id=N     the motor it hits (0 = every motor)
  e.g.     --fault drop-reply:id=3,at=2,count=20   --fault hw-error:id=2,bits=0x20,at=5
           --fault stop-streaming:at=4             --fault status-bits:bits=0x00020000,at=1,for=0.5
           --fault hand-move:id=3,angle=0.1,at=2,for=1
           --fault ft-reboot:at=3,for=0.5
)";
}

}  // namespace teleop::hw::rigsim

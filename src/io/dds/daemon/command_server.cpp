#include <string>

#include <teleop/io/dds/command_server.hpp>

#include "dds_entities.hpp"
#include "teleop_msgs.h"

namespace teleop::io::dds {
namespace {

constexpr dds_duration_t kStopPoll = DDS_MSECS(100);

const char* or_empty(const char* s) noexcept {
  return s != nullptr ? s : "";
}

}  // namespace

struct CommandServer::Entities {
  explicit Entities(dds_entity_t participant) : wake(participant) {}
  detail::Entity reader;
  detail::Entity writer;
  detail::WakeSet wake;
};

CommandServer::CommandServer(Participant& participant, CommandHandler& handler)
    : handler_(handler), entities_(std::make_unique<Entities>(participant.handle())) {
  const dds_entity_t p = participant.handle();
  Entities& e = *entities_;
  e.reader = detail::make_reader(p, &teleop_msgs_msg_dds__Command__desc, detail::kCommandTopic,
                                 detail::TopicQos::kReliable);
  e.writer = detail::make_writer(p, &teleop_msgs_msg_dds__CommandResult__desc,
                                 detail::kCommandResultTopic, detail::TopicQos::kReliable);
  e.wake.attach(e.reader);
  thread_ = std::thread([this] { serve_main(); });
}

CommandServer::~CommandServer() {
  stop_.store(true, std::memory_order_release);
  entities_->wake.wake();
  if (thread_.joinable()) thread_.join();
}

void CommandServer::serve_main() noexcept {
  while (!stop_.load(std::memory_order_acquire)) {
    entities_->wake.wait(kStopPoll);
    (void)detail::take_each<teleop_msgs_msg_dds__Command_>(
        entities_->reader, [this](const teleop_msgs_msg_dds__Command_& msg) { answer(&msg); });
  }
}

void CommandServer::answer(const void* message) noexcept {
  const auto& msg = *static_cast<const teleop_msgs_msg_dds__Command_*>(message);
  try {  // the strings allocate: a failure loses this one command, never the thread
    OperatorCommand command;
    command.id = msg.id;
    command.key = or_empty(msg.key);
    command.value = or_empty(msg.value);
    CommandReply reply;
    if (parse_command_kind(or_empty(msg.command), command.kind)) {
      reply = handler_.handle(command);
      handled_.fetch_add(1, std::memory_order_relaxed);
    } else {
      reply.accepted = false;
      reply.message = std::string("unknown command '") + or_empty(msg.command) +
                      "' (start, hold, enable, disable, clutch_on, clutch_off, clear, home, set, "
                      "get, reload)";
      unknown_.fetch_add(1, std::memory_order_relaxed);
    }
    teleop_msgs_msg_dds__CommandResult_ result{};
    result.id = command.id;  // whatever the handler put there: the request's
    result.accepted = reply.accepted;
    result.message = reply.message.data();
    result.value = reply.value.data();
    (void)dds_write(entities_->writer.get(), &result);
  } catch (...) {  // NOLINT(bugprone-empty-catch): std::bad_alloc only
  }
}

}  // namespace teleop::io::dds

#include <thread>
#include <unistd.h>

#include <teleop/io/dds/client/command_client.hpp>

#include "dds_entities.hpp"
#include "teleop_msgs.h"

namespace teleop::io::dds {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kMatchPoll = std::chrono::milliseconds(5);

bool matched(dds_entity_t writer, dds_entity_t reader) noexcept {
  dds_publication_matched_status_t pub{};
  dds_subscription_matched_status_t sub{};
  return dds_get_publication_matched_status(writer, &pub) == DDS_RETCODE_OK &&
         dds_get_subscription_matched_status(reader, &sub) == DDS_RETCODE_OK &&
         pub.current_count > 0 && sub.current_count > 0;
}

}  // namespace

struct CommandClient::Entities {
  explicit Entities(dds_entity_t participant) : wake(participant) {}
  detail::Entity writer;
  detail::Entity reader;
  detail::WakeSet wake;
};

CommandClient::CommandClient(Participant& participant)
    : entities_(std::make_unique<Entities>(participant.handle())),
      // Ids unique across clients (the pid) and requests (the count): a reply to another
      // client's request is never taken for ours.
      next_id_(static_cast<std::uint64_t>(::getpid()) << 32U) {
  const dds_entity_t p = participant.handle();
  entities_->writer = detail::make_writer(p, &teleop_msgs_msg_dds__Command__desc,
                                          detail::kCommandTopic, detail::TopicQos::kReliable);
  entities_->reader = detail::make_reader(p, &teleop_msgs_msg_dds__CommandResult__desc,
                                          detail::kCommandResultTopic, detail::TopicQos::kReliable);
  entities_->wake.attach(entities_->reader);
}

CommandClient::~CommandClient() = default;

std::optional<CommandReply> CommandClient::request(const std::string& command,
                                                   const std::string& key, const std::string& value,
                                                   std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  // Volatile topics: a request written before the server is matched, or answered before our
  // reader is matched, is lost. Wait for both directions first.
  while (!matched(entities_->writer.get(), entities_->reader.get())) {
    if (Clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(kMatchPoll);
  }
  const std::uint64_t id = ++next_id_;
  std::string c = command;
  std::string k = key;
  std::string v = value;
  teleop_msgs_msg_dds__Command_ msg{id, c.data(), k.data(), v.data()};
  detail::check(dds_write(entities_->writer.get(), &msg), "sending the command");

  std::optional<CommandReply> reply;
  while (!reply) {
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero()) break;
    entities_->wake.wait(std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
    (void)detail::take_each<teleop_msgs_msg_dds__CommandResult_>(
        entities_->reader, [&](const teleop_msgs_msg_dds__CommandResult_& r) {
          if (r.id != id) return;  // another client's, or an older request's
          reply = CommandReply{r.id, r.accepted, r.message != nullptr ? r.message : "",
                               r.value != nullptr ? r.value : ""};
        });
  }
  return reply;
}

}  // namespace teleop::io::dds

// Fuzzes the UDP master datagram (master_datagram.hpp) and the sequence check behind it. A
// refused datagram is refused for the first reason its layout gives (size, magic, version, CRC)
// and leaves the output untouched; an accepted one encodes back to itself (the reserved bytes
// as sent: 0) and decodes again to the same bits. Inputs whose first byte is odd are sealed
// first (magic, version and CRC made right) so the fuzzer also explores what lies past the CRC;
// the input is then cut into datagrams and passed through the order check (core::SequenceWindow),
// whose counts only grow and which a replay leaves unchanged.

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <limits>

#include <teleop/core/sequence_window.hpp>
#include <teleop/io/udp/crc32.hpp>
#include <teleop/io/udp/master_datagram.hpp>

#include "fuzz_support.hpp"

namespace udp = teleop::io::udp;

namespace {

bool same_bits(const udp::MasterDatagram& a, const udp::MasterDatagram& b) {
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  bool same = a.session == b.session && a.sequence == b.sequence && a.buttons == b.buttons &&
              bits(a.stamp_s) == bits(b.stamp_s);
  for (std::size_t i = 0; i < 3; ++i) same = same && bits(a.position_m[i]) == bits(b.position_m[i]);
  for (std::size_t i = 0; i < 4; ++i) {
    same = same && bits(a.quaternion_xyzw[i]) == bits(b.quaternion_xyzw[i]);
  }
  return same;
}

udp::MasterDatagram poisoned() {
  udp::MasterDatagram d;
  d.session = 0xA5A5A5A5U;
  d.sequence = 0x5A5A5A5AU;
  d.stamp_s = -1234.5;
  d.position_m = {1.0, 2.0, 3.0};
  d.quaternion_xyzw = {0.5, 0.5, 0.5, 0.5};
  d.buttons = 0xDEADBEEFU;
  return d;
}

std::uint32_t le32(const std::uint8_t* p) {
  return p[0] | (p[1] << 8U) | (static_cast<std::uint32_t>(p[2]) << 16U) |
         (static_cast<std::uint32_t>(p[3]) << 24U);
}

// The reason master_datagram.hpp's layout gives, worked out here on its own.
udp::DatagramReject expected_reason(std::span<const std::uint8_t> in) {
  if (in.size() < udp::kMasterHeaderBytes) return udp::DatagramReject::kShort;
  if (!std::equal(udp::kMasterMagic.begin(), udp::kMasterMagic.end(), in.begin())) {
    return udp::DatagramReject::kWrongMagic;
  }
  if ((in[4] | (in[5] << 8)) != udp::kMasterVersion) return udp::DatagramReject::kWrongVersion;
  if (in.size() < udp::kMasterDatagramBytes) return udp::DatagramReject::kShort;
  if (in.size() > udp::kMasterDatagramBytes) return udp::DatagramReject::kLong;
  if (le32(&in[udp::kMasterChecksumOffset]) != udp::crc32(in.first(udp::kMasterChecksumOffset))) {
    return udp::DatagramReject::kBadChecksum;
  }
  return udp::DatagramReject::kOk;
}

// One datagram: decode against the layout, and the round trip.
bool check_datagram(std::span<const std::uint8_t> in, udp::MasterDatagram& out) {
  udp::MasterDatagram d = poisoned();
  const udp::DatagramReject reason = udp::decode(in, d);
  FUZZ_CHECK(reason == expected_reason(in));
  FUZZ_CHECK(std::strcmp(udp::name_of(reason), "unknown") != 0);
  if (reason != udp::DatagramReject::kOk) {
    FUZZ_CHECK(same_bits(d, poisoned()));
    return false;
  }
  std::array<std::uint8_t, udp::kMasterDatagramBytes> again{};
  udp::encode(d, again);
  std::array<std::uint8_t, udp::kMasterDatagramBytes> as_sent{};
  std::copy(in.begin(), in.end(), as_sent.begin());
  as_sent[6] = as_sent[7] = 0;  // reserved: ignored on reading, sent as 0
  const std::uint32_t crc = udp::crc32(std::span(as_sent).first(udp::kMasterChecksumOffset));
  for (std::size_t i = 0; i < 4; ++i) {
    as_sent[udp::kMasterChecksumOffset + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  }
  FUZZ_CHECK(again == as_sent);
  udp::MasterDatagram back = poisoned();
  FUZZ_CHECK(udp::decode(again, back) == udp::DatagramReject::kOk && same_bits(back, d));
  out = d;
  return true;
}

void seal(std::span<std::uint8_t, udp::kMasterDatagramBytes> bytes) {
  std::copy(udp::kMasterMagic.begin(), udp::kMasterMagic.end(), bytes.begin());
  bytes[4] = static_cast<std::uint8_t>(udp::kMasterVersion);
  bytes[5] = 0;
  const std::uint32_t crc = udp::crc32(bytes.first(udp::kMasterChecksumOffset));
  for (std::size_t i = 0; i < 4; ++i) {
    bytes[udp::kMasterChecksumOffset + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  }
}

// The order check the UDP master runs on a datagram's sequence (core::SequenceWindow, restarted
// on a new session): what it takes becomes the newest, so its duplicate is refused; a refusal
// changes nothing, so the same number is refused again; a late one is counted once.
struct OrderCheck {
  teleop::core::SequenceWindow window;
  std::uint32_t session{0};
  bool any{false};
};

void judge_order(OrderCheck& order, const udp::MasterDatagram& d) {
  using teleop::core::SequenceOrder;
  if (!order.any || d.session != order.session) {
    order.window.restart();
    order.session = d.session;
    order.any = true;
  }
  const std::uint64_t lost = order.window.lost();
  const std::uint64_t reordered = order.window.reordered();
  const SequenceOrder result = order.window.judge(d.sequence);
  FUZZ_CHECK(order.window.reordered() >= reordered);
  if (result == SequenceOrder::kNewer) {
    order.window.take(d.sequence);
    FUZZ_CHECK(order.window.lost() >= lost && order.window.reordered() == reordered);
    FUZZ_CHECK(order.window.judge(d.sequence) == SequenceOrder::kDuplicate);
  } else if (result == SequenceOrder::kReordered) {
    FUZZ_CHECK(order.window.reordered() == reordered + 1 && order.window.lost() <= lost);
    FUZZ_CHECK(order.window.judge(d.sequence) == SequenceOrder::kDuplicate);
  } else {
    FUZZ_CHECK(order.window.lost() == lost && order.window.reordered() == reordered);
    FUZZ_CHECK(order.window.judge(d.sequence) == result);
  }
}

void seeds(const teleop::fuzz::SeedSink& sink) {
  // A master at rest, clutch released and enabled; the next one of its session; a restarted
  // sender; a NaN pose (parsed here, refused by the sample check); a datagram of a version 2.
  std::array<std::uint8_t, udp::kMasterDatagramBytes> bytes{};
  udp::MasterDatagram d;
  d.session = 0x1234ABCDU;
  d.sequence = 1;
  d.stamp_s = 1234.5678;
  d.position_m = {0.10, -0.02, 0.30};
  d.quaternion_xyzw = {0.0, 0.0, 0.38268343236508978, 0.92387953251128674};
  d.buttons = udp::kButtonEnable;
  udp::encode(d, bytes);
  sink("datagram_enabled", bytes);
  teleop::fuzz::Bytes two{1};  // odd first byte: a burst, sealed
  two.insert(two.end(), bytes.begin(), bytes.end());
  d.sequence = 2;
  d.stamp_s += 0.001;
  d.position_m[0] += 0.0005;
  d.buttons |= udp::kButtonClutch;
  udp::encode(d, bytes);
  two.insert(two.end(), bytes.begin(), bytes.end());
  sink("datagram_next_clutched", two);
  d.session = 7;
  d.sequence = 0xFFFFFFFFU;  // about to wrap
  udp::encode(d, bytes);
  sink("datagram_new_session_wrapping", bytes);
  d.position_m[1] = std::numeric_limits<double>::quiet_NaN();
  udp::encode(d, bytes);
  sink("datagram_nan", bytes);
  bytes[4] = 2;
  sink("datagram_version_2", bytes);
  sink("datagram_short", std::span(bytes).first(40));
}

}  // namespace

TELEOP_FUZZ_SEEDS(seeds)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto in = std::span(data, size);
  udp::MasterDatagram d;
  const bool sealed = size > 0 && (data[0] & 1U) != 0;
  if (!sealed) {
    // As it came off the socket: one datagram; and as a burst of 88-byte ones, in order.
    if (check_datagram(in, d)) {
      OrderCheck order;
      judge_order(order, d);
    }
    return 0;
  }
  OrderCheck order;
  for (std::size_t at = 1; at < size; at += udp::kMasterDatagramBytes) {
    std::array<std::uint8_t, udp::kMasterDatagramBytes> bytes{};
    const auto part = in.subspan(at, std::min(udp::kMasterDatagramBytes, size - at));
    std::copy(part.begin(), part.end(), bytes.begin());
    seal(bytes);
    FUZZ_CHECK(check_datagram(bytes, d));
    judge_order(order, d);
  }
  return 0;
}

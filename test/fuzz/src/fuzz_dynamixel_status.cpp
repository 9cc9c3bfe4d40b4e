// Fuzzes the DYNAMIXEL Protocol 2.0 reply parser as DynamixelBus::receive drives it: the input,
// split into reads of varying size, fills a receive buffer of the bus's size, and parse_packet
// takes packets off its front until it needs more. Every outcome is checked against the wire
// format (header, LEN, CRC-16, stuffing), and what parses is encoded again with the project's
// encoders and parsed back to the same packet. The first byte picks the mode: a byte stream
// (stuffed, as plain replies; or positional, as a fast sync read reply) or a round trip from
// fields (a status packet, a fast sync read reply).

#include <algorithm>
#include <array>
#include <cstring>

#include <teleop/hw/dynamixel/packet_codec.hpp>

#include "fuzz_support.hpp"

namespace dxl = teleop::hw::dynamixel;
using teleop::fuzz::ByteReader;

namespace {

constexpr std::array<std::uint8_t, 4> kHeader{0xFF, 0xFF, 0xFD, 0x00};
constexpr std::size_t kRxBytes = dxl::kMaxPacketBytes * 4;  // DynamixelBus's receive buffer
constexpr std::size_t kMaxChainMotors = 6;

bool same_bytes(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}

bool header_at(std::span<const std::uint8_t> in, std::size_t at) {
  return at + kHeader.size() <= in.size() && std::equal(kHeader.begin(), kHeader.end(), &in[at]);
}

// What any parsed packet must satisfy, and its re-encoding parsing back to the same packet.
void check_packet(std::span<const std::uint8_t> wire, const dxl::Packet& p,
                  std::span<const std::uint8_t> scratch, bool unstuff) {
  const std::size_t length = dxl::le16(&wire[5]);
  FUZZ_CHECK(p.id == wire[4]);
  FUZZ_CHECK(p.instruction == wire[7]);
  FUZZ_CHECK(p.params.data() >= scratch.data() &&
             p.params.data() + p.params.size() <= scratch.data() + scratch.size());
  // Unstuffing only removes bytes; a positional reply keeps them all.
  FUZZ_CHECK(p.params.size() + 1 + dxl::kCrcBytes <= length);
  if (!unstuff) {
    FUZZ_CHECK(same_bytes(p.params, wire.subspan(dxl::kHeaderBytes + 1, length - 3)));
    return;
  }
  std::array<std::uint8_t, dxl::kMaxPacketBytes * 2> again{};
  dxl::PacketWriter w(again, p.id, p.instruction);
  w.bytes(p.params);
  const std::size_t n = w.finish();
  if (n == 0) return;  // stuffing made it longer than a packet may be
  std::array<std::uint8_t, dxl::kMaxPacketBytes> scratch2{};
  dxl::Packet q;
  const dxl::ParseOutcome o = dxl::parse_packet(std::span(again).first(n), scratch2, q, true);
  if (n > dxl::kMaxPacketBytes) {
    FUZZ_CHECK(o.result == dxl::ParseResult::kMalformed);
    return;
  }
  FUZZ_CHECK(o.result == dxl::ParseResult::kPacket && o.consumed == n && o.skipped == 0);
  FUZZ_CHECK(q.id == p.id && q.instruction == p.instruction && same_bytes(q.params, p.params));
}

void check_status(const dxl::Packet& p) {
  dxl::Status s;
  if (!dxl::as_status(p, s)) {
    FUZZ_CHECK(p.instruction != 0x55 || p.params.empty());
    return;
  }
  FUZZ_CHECK(s.id == p.id && s.error == p.params[0] && s.data.size() + 1 == p.params.size());
  // Every shape a fast sync read of the chain may expect: blocks lie inside the reply.
  for (std::size_t count = 1; count <= kMaxChainMotors; ++count) {
    for (std::size_t length = 0; length <= dxl::kStateBytes; ++length) {
      for (std::size_t i = 0; i <= count; ++i) {
        dxl::FastEntry e;
        if (!dxl::fast_entry(s, i, count, length, e)) continue;
        FUZZ_CHECK(i < count && e.data.size() == length);
        FUZZ_CHECK(e.data.data() >= s.data.data() &&
                   e.data.data() + e.data.size() <= s.data.data() + s.data.size());
      }
    }
  }
}

// One parse_packet call's outcome against the wire format.
void check_outcome(std::span<const std::uint8_t> in, const dxl::ParseOutcome& o,
                   const dxl::Packet& p, std::span<const std::uint8_t> scratch, bool unstuff) {
  FUZZ_CHECK(o.skipped <= o.consumed && o.consumed <= in.size());
  for (std::size_t i = 0; i < o.skipped; ++i) FUZZ_CHECK(!header_at(in, i));  // noise only
  if (o.result == dxl::ParseResult::kNeedMore) {
    if (!header_at(in, o.skipped)) {  // no header: at most a header's prefix is kept
      FUZZ_CHECK(o.consumed == o.skipped && in.size() - o.consumed < kHeader.size());
      return;
    }
    FUZZ_CHECK(o.consumed == o.skipped);
    const std::size_t rest = in.size() - o.skipped;
    FUZZ_CHECK(rest < dxl::kHeaderBytes ||
               rest < dxl::kHeaderBytes + dxl::le16(&in[o.skipped + 5]));
    return;
  }
  FUZZ_CHECK(header_at(in, o.skipped) && in.size() - o.skipped >= dxl::kHeaderBytes);
  const std::size_t length = dxl::le16(&in[o.skipped + 5]);
  if (o.result == dxl::ParseResult::kMalformed) {
    FUZZ_CHECK(o.consumed == o.skipped + 1);  // only the header's first byte: resync after it
    FUZZ_CHECK(length < 3 || length + dxl::kHeaderBytes > dxl::kMaxPacketBytes);
    return;
  }
  const std::size_t total = dxl::kHeaderBytes + length;
  FUZZ_CHECK(o.consumed == o.skipped + total);
  const auto wire = in.subspan(o.skipped, total);
  const bool crc_good = dxl::crc16(wire.first(total - 2)) == dxl::le16(&wire[total - 2]);
  if (o.result == dxl::ParseResult::kCrcError) {
    FUZZ_CHECK(!crc_good);
    return;
  }
  FUZZ_CHECK(o.result == dxl::ParseResult::kPacket && crc_good);
  check_packet(wire, p, scratch, unstuff);
  check_status(p);
}

// The bus's receive loop over the input as the line delivers it.
void parse_stream(ByteReader& r, bool unstuff) {
  std::array<std::uint8_t, kRxBytes> rx{};
  std::array<std::uint8_t, dxl::kMaxPacketBytes> scratch{};
  std::size_t rx_size = 0;
  while (!r.empty()) {
    // A read's size comes from the input (1 to 64 bytes): packets split across reads.
    const std::size_t want = 1 + (r.u8() % 64);
    const auto chunk = r.bytes(std::min(want, rx.size() - rx_size));
    std::copy(chunk.begin(), chunk.end(), rx.begin() + static_cast<std::ptrdiff_t>(rx_size));
    rx_size += chunk.size();
    for (;;) {
      dxl::Packet p;
      const auto in = std::span<const std::uint8_t>(rx).first(rx_size);
      const dxl::ParseOutcome o = dxl::parse_packet(in, scratch, p, unstuff);
      check_outcome(in, o, p, scratch, unstuff);
      if (o.consumed > 0) {
        std::memmove(rx.data(), rx.data() + o.consumed, rx_size - o.consumed);
        rx_size -= o.consumed;
      }
      if (o.result == dxl::ParseResult::kNeedMore) break;
    }
    if (rx_size == rx.size()) rx_size = 0;  // full of noise without a packet: start over
  }
}

// A status packet from fields: encoded, parsed back to the same fields, after any noise.
void status_round_trip(ByteReader& r) {
  const std::uint8_t id = r.u8();
  const std::uint8_t error = r.u8();
  const std::size_t noise = r.u8() % 8;
  std::array<std::uint8_t, dxl::kMaxPacketBytes * 2> wire{};
  for (std::size_t i = 0; i < noise; ++i) wire[i] = r.u8();
  const auto data = r.bytes(dxl::kMaxPacketBytes);
  const std::size_t n = dxl::encode_status(std::span(wire).subspan(noise), id, error, data);
  FUZZ_CHECK(n > 0);  // twice the largest packet always fits
  std::array<std::uint8_t, dxl::kMaxPacketBytes> scratch{};
  const auto in = std::span<const std::uint8_t>(wire).first(noise + n);
  std::size_t at = 0;  // past noise, which may itself hold a header
  for (;;) {
    dxl::Packet p;
    const dxl::ParseOutcome o = dxl::parse_packet(in.subspan(at), scratch, p, true);
    check_outcome(in.subspan(at), o, p, scratch, true);
    const std::size_t found = at + o.skipped;
    // A header in the noise whose LEN reaches into the packet waits for more bytes, or takes
    // the packet's bytes as its own (a CRC error, or by chance a packet): what the line would
    // do; the packet is then not reached here.
    if (found < noise && o.result != dxl::ParseResult::kMalformed &&
        !(o.result == dxl::ParseResult::kCrcError && at + o.consumed <= noise)) {
      return;
    }
    if (o.result == dxl::ParseResult::kNeedMore) {
      FUZZ_CHECK(n > dxl::kMaxPacketBytes);  // refused as malformed, so never reached whole
      return;
    }
    if (found == noise && o.result == dxl::ParseResult::kPacket) {
      FUZZ_CHECK(n <= dxl::kMaxPacketBytes);
      dxl::Status s;
      FUZZ_CHECK(dxl::as_status(p, s));
      FUZZ_CHECK(s.id == id && s.error == error && same_bytes(s.data, data));
      FUZZ_CHECK(at + o.consumed == in.size());
      return;
    }
    FUZZ_CHECK(
        found < noise ||
        (found == noise && o.result == dxl::ParseResult::kMalformed && n > dxl::kMaxPacketBytes) ||
        n > dxl::kMaxPacketBytes);
    at += o.consumed;
  }
}

// A fast sync read reply from fields: each motor's block comes back by fast_entry.
void fast_reply_round_trip(ByteReader& r) {
  const std::size_t count = 1 + r.u8() % kMaxChainMotors;
  const std::uint16_t length = r.u8() % (dxl::kStateBytes + 1);
  std::array<std::uint8_t, kMaxChainMotors> ids{}, errors{};
  std::array<std::uint8_t, kMaxChainMotors * dxl::kStateBytes> data{};
  for (std::size_t i = 0; i < count; ++i) {
    ids[i] = r.u8();
    errors[i] = r.u8();
  }
  for (std::size_t k = 0; k < count * length; ++k) data[k] = r.u8();
  std::array<std::uint8_t, dxl::kMaxPacketBytes> wire{};
  const std::size_t n =
      dxl::encode_fast_reply(wire, std::span(ids).first(count), std::span(errors).first(count),
                             length, std::span(data).first(count * length));
  FUZZ_CHECK(n == dxl::kHeaderBytes + 1 + count * (length + 4U));
  std::array<std::uint8_t, dxl::kMaxPacketBytes> scratch{};
  dxl::Packet p;
  const auto in = std::span<const std::uint8_t>(wire).first(n);
  const dxl::ParseOutcome o = dxl::parse_packet(in, scratch, p, false);
  check_outcome(in, o, p, scratch, false);
  FUZZ_CHECK(o.result == dxl::ParseResult::kPacket && o.consumed == n);
  dxl::Status s;
  FUZZ_CHECK(dxl::as_status(p, s) && s.id == dxl::kBroadcastId);
  for (std::size_t i = 0; i < count; ++i) {
    dxl::FastEntry e;
    FUZZ_CHECK(dxl::fast_entry(s, i, count, length, e));
    FUZZ_CHECK(e.id == ids[i] && e.error == errors[i] &&
               same_bytes(e.data, std::span(data).subspan(i * length, length)));
  }
  dxl::FastEntry past;
  FUZZ_CHECK(!dxl::fast_entry(s, count, count, length, past));
}

void seeds(const teleop::fuzz::SeedSink& sink) {
  using teleop::fuzz::Bytes;
  // Mode byte 0 (a stuffed stream), then the read-size byte before each chunk of 64.
  const auto stream = [](std::initializer_list<std::span<const std::uint8_t>> parts) {
    Bytes joined;
    for (const auto& part : parts) joined.insert(joined.end(), part.begin(), part.end());
    Bytes out{0};
    for (std::size_t i = 0; i < joined.size(); i += 64) {
      out.push_back(63);
      out.insert(out.end(), joined.begin() + static_cast<std::ptrdiff_t>(i),
                 joined.begin() + static_cast<std::ptrdiff_t>(std::min(joined.size(), i + 64)));
    }
    return out;
  };
  // The e-manual's examples: ID 1's ping reply (XM430-W210, model 1030, firmware 38) and its
  // reply to a read of Present Position (166).
  const Bytes ping_reply{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00,
                         0x55, 0x00, 0x06, 0x04, 0x26, 0x65, 0x5D};
  const Bytes read_reply{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x08, 0x00, 0x55,
                         0x00, 0xA6, 0x00, 0x00, 0x00, 0x8C, 0xC0};
  for (const Bytes* doc : {&ping_reply, &read_reply}) {  // as printed, CRC included
    std::array<std::uint8_t, dxl::kMaxPacketBytes> scratch{};
    dxl::Packet p;
    const dxl::ParseOutcome o = dxl::parse_packet(*doc, scratch, p);
    FUZZ_CHECK(o.result == dxl::ParseResult::kPacket && o.consumed == doc->size());
  }
  // The project's encoder: a state read of ID 3 (current, velocity, position), a reply whose
  // data needs stuffing, a hardware-error alert, and one with a CRC error.
  std::array<std::uint8_t, dxl::kMaxPacketBytes> buf{};
  const std::array<std::uint8_t, 10> state{0x10, 0x00, 0xFB, 0xFF, 0xFF,
                                           0xFF, 0x00, 0x08, 0x00, 0x00};
  Bytes state_reply(
      buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(dxl::encode_status(buf, 3, 0, state)));
  const std::array<std::uint8_t, 4> header_like{0xFF, 0xFF, 0xFD, 0x01};
  Bytes stuffed(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(
                                               dxl::encode_status(buf, 2, 0, header_like)));
  Bytes alert(buf.begin(),
              buf.begin() + static_cast<std::ptrdiff_t>(dxl::encode_status(buf, 4, 0x80, {})));
  Bytes crc_error = state_reply;
  crc_error.back() ^= 0x01;
  const Bytes noise{0x00, 0xFF, 0xFF, 0xFD, 0x13, 0xFF};
  sink("ping_reply", stream({ping_reply}));
  sink("read_reply", stream({read_reply}));
  sink("state_reply", stream({state_reply}));
  sink("stuffed_reply", stream({stuffed}));
  sink("alert_reply", stream({alert}));
  sink("noise_crc_error_then_reply", stream({noise, crc_error, state_reply}));
  sink("six_replies", stream({ping_reply, read_reply, state_reply, stuffed, alert, read_reply}));
  // A fast sync read reply of the six motors' states, positional (mode byte 1).
  const std::array<std::uint8_t, 6> ids{1, 2, 3, 4, 5, 6};
  const std::array<std::uint8_t, 6> errors{0, 0, 0x80, 0, 0, 0};
  std::array<std::uint8_t, 60> states{};
  for (std::size_t i = 0; i < states.size(); ++i) states[i] = static_cast<std::uint8_t>(i * 7);
  const std::size_t fast_n = dxl::encode_fast_reply(buf, ids, errors, 10, states);
  Bytes fast_bytes(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(fast_n));
  Bytes fast = stream({fast_bytes});
  fast[0] = 1;
  sink("fast_sync_read_reply", fast);
  // Round trips from fields (mode bytes 2 and 3).
  Bytes status_fields{2, 5, 0x00, 3, 0xAA, 0xBB, 0xCC};
  status_fields.insert(status_fields.end(), state.begin(), state.end());
  sink("status_fields", status_fields);
  Bytes fast_fields{3, 5, 10};
  for (std::size_t i = 0; i < 6; ++i) fast_fields.insert(fast_fields.end(), {ids[i], errors[i]});
  fast_fields.insert(fast_fields.end(), states.begin(), states.end());
  sink("fast_fields", fast_fields);
}

}  // namespace

TELEOP_FUZZ_SEEDS(seeds)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader r(std::span(data, size));
  switch (r.u8() % 4) {
    case 0:
      parse_stream(r, true);
      break;
    case 1:
      parse_stream(r, false);
      break;
    case 2:
      status_round_trip(r);
      break;
    default:
      fast_reply_round_trip(r);
      break;
  }
  return 0;
}

// Fuzzes the ATI Net F/T RDT codec: the 36-byte record NetFtSensor parses from each datagram
// (and the 8-byte request rig-sim parses). A datagram of any other size is refused and leaves
// the output untouched; one of the right size parses, and encoding what was parsed gives the
// datagram back byte for byte.

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>

#include <teleop/hw/ati/rdt_codec.hpp>

#include "fuzz_support.hpp"

namespace ati = teleop::hw::ati;

namespace {

// An output filled with a pattern no parse writes by chance, to see that a refusal wrote nothing.
template <class T>
T poisoned() {
  T value;
  std::memset(&value, 0xA5, sizeof value);
  return value;
}

template <class T>
bool untouched(const T& value) {
  const T pattern = poisoned<T>();
  return std::memcmp(&value, &pattern, sizeof value) == 0;
}

void check_record(std::span<const std::uint8_t> in) {
  auto record = poisoned<ati::RdtRecord>();
  const bool ok = ati::parse_record(in, record);
  FUZZ_CHECK(ok == (in.size() == ati::kRdtRecordBytes));
  if (!ok) {
    FUZZ_CHECK(untouched(record));
    return;
  }
  std::array<std::uint8_t, ati::kRdtRecordBytes> again{};
  ati::encode_record(record, again);
  FUZZ_CHECK(std::equal(again.begin(), again.end(), in.begin()));
  // The sequence distance the sensor judges order by is antisymmetric and wraps.
  const std::int32_t d = ati::sequence_difference(record.rdt_sequence, record.ft_sequence);
  FUZZ_CHECK(d == std::numeric_limits<std::int32_t>::min() ||
             ati::sequence_difference(record.ft_sequence, record.rdt_sequence) == -d);
  FUZZ_CHECK(record.ft_sequence + static_cast<std::uint32_t>(d) == record.rdt_sequence);
}

void check_request(std::span<const std::uint8_t> in) {
  auto request = poisoned<ati::RdtRequest>();
  const bool ok = ati::parse_request(in, request);
  FUZZ_CHECK(ok == (in.size() == ati::kRdtRequestBytes && in[0] == 0x12 && in[1] == 0x34));
  if (!ok) {
    FUZZ_CHECK(untouched(request));
    return;
  }
  std::array<std::uint8_t, ati::kRdtRequestBytes> again{};
  ati::encode_request(request, again);
  FUZZ_CHECK(std::equal(again.begin(), again.end(), in.begin()));
}

void seeds(const teleop::fuzz::SeedSink& sink) {
  std::array<std::uint8_t, ati::kRdtRecordBytes> record{};
  // A Net F/T at rest with a 5 N load on z (counts per force 1,000,000 as on the Nano17's
  // calibration), a healthy status; then a saturated gauge and the error summary bit.
  ati::RdtRecord r{1000, 41000, 0, {12, -40, 5000000, 300, -120, 7}};
  ati::encode_record(r, record);
  sink("record_healthy", record);
  r.rdt_sequence = 1001;
  r.ft_sequence = 41004;
  r.status = ati::kStatusErrorSummary | ati::kStatusSaturation;
  r.counts = {2147483647, -2147483647 - 1, 0, 1, -1, 65536};
  ati::encode_record(r, record);
  sink("record_saturated", record);
  r = ati::RdtRecord{0xFFFFFFFFU, 0xFFFFFFFEU, 0, {}};  // the sequence about to wrap
  ati::encode_record(r, record);
  sink("record_wrapping", record);
  std::array<std::uint8_t, ati::kRdtRequestBytes> request{};
  ati::encode_request({ati::RdtCommand::kStartRealtime, 0}, request);
  sink("request_start_realtime", request);
  ati::encode_request({ati::RdtCommand::kSetBias, 0}, request);
  sink("request_set_bias", request);
  ati::encode_request({ati::RdtCommand::kStartBuffered, 10}, request);
  sink("request_buffered_10", request);
}

}  // namespace

TELEOP_FUZZ_SEEDS(seeds)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto in = std::span(data, size);
  check_record(in);
  check_request(in);
  return 0;
}

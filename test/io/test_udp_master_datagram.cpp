#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/io/udp/crc32.hpp>
#include <teleop/io/udp/master_datagram.hpp>

namespace teleop::io::udp {
namespace {

// Written by Python's struct.pack('<4sHHIId3d4dI', ...) and zlib.crc32, independently of the
// codec: session 0xA1B2C3D4, sequence 7, stamp 12.5 s, position (1, −2, 250) mm, quaternion
// (0, 0, 0.6, 0.8), buttons clutch | enable.
constexpr std::array<std::uint8_t, kMasterDatagramBytes> kGolden{
    0x54, 0x4C, 0x4D, 0x53, 0x01, 0x00, 0x00, 0x00, 0xD4, 0xC3, 0xB2, 0xA1, 0x07, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x29, 0x40, 0xFC, 0xA9, 0xF1, 0xD2, 0x4D, 0x62,
    0x50, 0x3F, 0xFC, 0xA9, 0xF1, 0xD2, 0x4D, 0x62, 0x60, 0xBF, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0xD0, 0x3F, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x33, 0x33, 0x33, 0x33, 0x33, 0x33, 0xE3, 0x3F, 0x9A, 0x99, 0x99,
    0x99, 0x99, 0x99, 0xE9, 0x3F, 0x03, 0x00, 0x00, 0x00, 0x01, 0x82, 0x62, 0x94};

MasterDatagram golden_datagram() {
  MasterDatagram d;
  d.session = 0xA1B2C3D4U;
  d.sequence = 7;
  d.stamp_s = 12.5;
  d.position_m = {0.001, -0.002, 0.25};
  d.quaternion_xyzw = {0.0, 0.0, 0.6, 0.8};
  d.buttons = kButtonClutch | kButtonEnable;
  return d;
}

bool same(const MasterDatagram& a, const MasterDatagram& b) {
  return std::memcmp(&a.stamp_s, &b.stamp_s, sizeof a.stamp_s) == 0 && a.session == b.session &&
         a.sequence == b.sequence && a.buttons == b.buttons &&
         std::memcmp(a.position_m.data(), b.position_m.data(), sizeof a.position_m) == 0 &&
         std::memcmp(a.quaternion_xyzw.data(), b.quaternion_xyzw.data(),
                     sizeof a.quaternion_xyzw) == 0;
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  constexpr std::string_view kCheck = "123456789";
  std::array<std::uint8_t, kCheck.size()> bytes{};
  std::memcpy(bytes.data(), kCheck.data(), kCheck.size());
  EXPECT_EQ(crc32(bytes), 0xCBF43926U);
  EXPECT_EQ(crc32({}), 0U);
}

TEST(MasterDatagram, EncodesTheGoldenBytesAndDecodesThemBack) {
  std::array<std::uint8_t, kMasterDatagramBytes> out{};
  encode(golden_datagram(), out);
  EXPECT_EQ(out, kGolden);
  MasterDatagram d;
  ASSERT_EQ(decode(kGolden, d), DatagramReject::kOk);
  EXPECT_TRUE(same(d, golden_datagram()));
}

TEST(MasterDatagram, NamesEachWayADatagramIsMalformed) {
  MasterDatagram d;
  const std::span<const std::uint8_t> golden(kGolden);
  EXPECT_EQ(decode(golden.first(0), d), DatagramReject::kShort);
  EXPECT_EQ(decode(golden.first(7), d), DatagramReject::kShort);
  EXPECT_EQ(decode(golden.first(87), d), DatagramReject::kShort);
  std::vector<std::uint8_t> longer(kGolden.begin(), kGolden.end());
  longer.push_back(0);
  EXPECT_EQ(decode(longer, d), DatagramReject::kLong);
  for (const std::size_t at : {0U, 3U}) {
    auto bad = kGolden;
    bad[at] ^= 0x20U;  // "tLMS"
    EXPECT_EQ(decode(bad, d), DatagramReject::kWrongMagic) << at;
  }
  auto v2 = kGolden;
  v2[4] = 2;
  EXPECT_EQ(decode(v2, d), DatagramReject::kWrongVersion);
  EXPECT_EQ(decode(std::span<const std::uint8_t>(v2).first(20), d), DatagramReject::kWrongVersion);
  for (const std::size_t at : {6U, 8U, 16U, 50U, 80U, 84U, 87U}) {  // every part is covered
    auto flipped = kGolden;
    flipped[at] ^= 0x01U;
    EXPECT_EQ(decode(flipped, d), DatagramReject::kBadChecksum) << at;
  }
  EXPECT_EQ(d.sequence, 0U);  // nothing refused was written
}

// Property: random datagrams survive encode → decode bit for bit, NaN payloads included (the
// codec carries them; judging them is the sample check's job).
TEST(MasterDatagram, PropertyRoundTripIsExact) {
  std::mt19937_64 rng(20261214);
  for (int i = 0; i < 10000; ++i) {
    MasterDatagram d;
    d.session = static_cast<std::uint32_t>(rng());
    d.sequence = static_cast<std::uint32_t>(rng());
    d.buttons = static_cast<std::uint32_t>(rng());
    auto any_double = [&] { return std::bit_cast<double>(rng()); };
    d.stamp_s = any_double();
    for (double& x : d.position_m) x = any_double();
    for (double& x : d.quaternion_xyzw) x = any_double();
    std::array<std::uint8_t, kMasterDatagramBytes> bytes{};
    encode(d, bytes);
    MasterDatagram back;
    ASSERT_EQ(decode(bytes, back), DatagramReject::kOk);
    ASSERT_TRUE(same(back, d)) << i;
  }
}

// Fuzz: random bytes, random truncations and single-bit flips of a good datagram never crash
// and are never accepted (a CRC-32 detects every 1-bit error; random bytes pass only by a
// 2⁻³² chance, which this seed does not hit).
TEST(MasterDatagram, FuzzNeverAcceptsGarbage) {
  std::mt19937 rng(20261215);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> size(0, 200);
  std::array<std::size_t, kDatagramRejectCount> seen{};
  for (int i = 0; i < 50000; ++i) {
    std::vector<std::uint8_t> bytes(size(rng));
    for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(rng));
    if (i % 4 != 0 && bytes.size() >= kMasterHeaderBytes) {  // a good magic (and version)
      const std::size_t good = i % 4 == 1 ? kMasterMagic.size() : kMasterHeaderBytes;
      std::copy(kGolden.begin(), kGolden.begin() + static_cast<std::ptrdiff_t>(good),
                bytes.begin());
    }
    MasterDatagram d;
    const DatagramReject r = decode(bytes, d);
    ASSERT_NE(r, DatagramReject::kOk) << i;
    ++seen[static_cast<std::size_t>(r)];
  }
  for (std::size_t k = 1; k < kDatagramRejectCount; ++k) EXPECT_GT(seen[k], 0U) << k;
  for (std::size_t bit = 0; bit < 8 * kMasterDatagramBytes; ++bit) {
    auto flipped = kGolden;
    flipped[bit / 8] ^= static_cast<std::uint8_t>(1U << (bit % 8));
    MasterDatagram d;
    ASSERT_NE(decode(flipped, d), DatagramReject::kOk) << bit;
  }
}

}  // namespace
}  // namespace teleop::io::udp

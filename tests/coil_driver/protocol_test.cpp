// The firmware protocol: COBS, CRC-16, every message type, corrupted and random streams.

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string_view>

#include <gtest/gtest.h>

#include "coil_driver/cobs.hpp"
#include "coil_driver/crc16.hpp"
#include "coil_driver/protocol.hpp"

namespace mmc::coil::protocol {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::vector<Packet> decode_all(const Bytes& stream, FrameDecoder& decoder) {
  std::vector<Packet> out;
  decoder.feed(stream, out);
  return out;
}

std::vector<Packet> decode_all(const Bytes& stream) {
  FrameDecoder decoder;
  return decode_all(stream, decoder);
}

std::vector<Packet> one_of_each() {
  Telemetry t;
  t.current_ua = {4999999, -2147483647 - 1, 0};
  t.temperature_mc = {25000, -40000, 2147483647};
  t.faults = 0xFFFF;
  t.last_seq = 0xFFFFFFFF;
  return {
      {0, Setpoint{{1500000, -250000, 7}}},
      {1, Heartbeat{}},
      {0x80000000, Reset{}},
      {0xFFFFFFFF, VersionRequest{}},
      {42, t},
      {43, FaultReport{0x0005}},
      {44, Version{1, "mmc-coil-emulator"}},
      {45, Version{7, ""}},
      {46, Version{1, std::string(kMaxFirmwareName, 'x')}},
  };
}

TEST(Crc16, CcittFalseCheckValue) {
  constexpr std::string_view check = "123456789";
  const Bytes data(check.begin(), check.end());
  EXPECT_EQ(crc16_ccitt(data), 0x29B1);
  EXPECT_EQ(crc16_ccitt({}), 0xFFFF);
}

TEST(Cobs, KnownEncodings) {
  EXPECT_EQ(cobs_encode(Bytes{}), (Bytes{0x01}));
  EXPECT_EQ(cobs_encode(Bytes{0x00}), (Bytes{0x01, 0x01}));
  EXPECT_EQ(cobs_encode(Bytes{0x11, 0x22, 0x00, 0x33}), (Bytes{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(cobs_encode(Bytes{0x11, 0x00, 0x00, 0x00}), (Bytes{0x02, 0x11, 0x01, 0x01, 0x01}));
  Bytes run(254);
  std::iota(run.begin(), run.end(), 1);  // 1 ... 254, no zero
  Bytes expected{0xFF};
  expected.insert(expected.end(), run.begin(), run.end());
  expected.push_back(0x01);
  EXPECT_EQ(cobs_encode(run), expected);
}

TEST(Cobs, RoundTripsWithoutZeroBytes) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 2000; ++i) {
    const std::size_t n = i < 600 ? static_cast<std::size_t>(i) : rng() % 1200;
    const unsigned zero_every = 1 + static_cast<unsigned>(rng() % 300);  // from dense to none
    Bytes data(n);
    for (auto& b : data) b = rng() % zero_every == 0 ? 0 : static_cast<std::uint8_t>(1 + rng() % 255);
    const Bytes stuffed = cobs_encode(data);
    EXPECT_EQ(std::count(stuffed.begin(), stuffed.end(), 0), 0);
    EXPECT_LE(stuffed.size(), n + n / 254 + 1);
    const auto back = cobs_decode(stuffed);
    ASSERT_TRUE(back) << n;
    EXPECT_EQ(*back, data);
  }
}

TEST(Cobs, InvalidInputIsRefused) {
  EXPECT_FALSE(cobs_decode(Bytes{0x00}));
  EXPECT_FALSE(cobs_decode(Bytes{0x05, 0x11, 0x22}));  // promises 4 bytes, has 2
  EXPECT_FALSE(cobs_decode(Bytes{0x03, 0x11, 0x00}));
}

TEST(Protocol, EveryMessageTypeRoundTrips) {
  for (const Packet& p : one_of_each()) {
    const Bytes frame = encode(p);
    EXPECT_EQ(frame.front(), 0);
    EXPECT_EQ(frame.back(), 0);
    EXPECT_EQ(std::count(frame.begin(), frame.end(), 0), 2);
    EXPECT_LE(frame.size(), kMaxStuffedFrame + 2);
    const auto decoded = decode_all(frame);
    ASSERT_EQ(decoded.size(), 1u) << "type index " << p.message.index();
    EXPECT_EQ(decoded[0], p) << "type index " << p.message.index();
  }
}

TEST(Protocol, AFirmwareNameLongerThanAllowedIsCut) {
  const auto decoded = decode_all(encode({3, Version{1, std::string(100, 'y')}}));
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(std::get<Version>(decoded[0].message).firmware, std::string(kMaxFirmwareName, 'y'));
}

TEST(Protocol, EverySingleBitFlipIsRejected) {
  for (const Packet& p : one_of_each()) {
    const Bytes frame = encode(p);
    for (std::size_t byte = 1; byte + 1 < frame.size(); ++byte) {
      for (int bit = 0; bit < 8; ++bit) {
        Bytes bad = frame;
        bad[byte] ^= static_cast<std::uint8_t>(1u << bit);
        FrameDecoder decoder;
        EXPECT_TRUE(decode_all(bad, decoder).empty()) << "byte " << byte << " bit " << bit;
        EXPECT_GE(decoder.counters().bad_frames, 1u);
        // The stream resynchronises: the next good frame comes through.
        const auto after = decode_all(frame, decoder);
        ASSERT_EQ(after.size(), 1u);
        EXPECT_EQ(after[0], p);
      }
    }
  }
}

TEST(Protocol, TruncatedFramesAreRejectedAndTheStreamResynchronises) {
  for (const Packet& p : one_of_each()) {
    const Bytes frame = encode(p);
    for (std::size_t keep = 1; keep + 1 < frame.size(); ++keep) {
      Bytes stream(frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(keep));  // cut mid-frame
      stream.insert(stream.end(), frame.begin(), frame.end());                      // then a whole one
      const auto decoded = decode_all(stream);
      ASSERT_EQ(decoded.size(), 1u) << "kept " << keep;
      EXPECT_EQ(decoded[0], p);
    }
  }
}

TEST(Protocol, GarbageBetweenFramesIsSkipped) {
  std::mt19937_64 rng(2);
  const std::vector<Packet> packets = one_of_each();
  Bytes stream;
  std::vector<Packet> sent;
  for (int i = 0; i < 500; ++i) {
    const Packet& p = packets[rng() % packets.size()];
    const Bytes frame = encode(p);
    stream.insert(stream.end(), frame.begin(), frame.end());
    sent.push_back(p);
    const std::size_t garbage = rng() % 100;
    const bool with_zeros = rng() % 2 == 0;
    for (std::size_t g = 0; g < garbage; ++g) {
      const auto b = static_cast<std::uint8_t>(rng());
      stream.push_back(with_zeros || b != 0 ? b : 0x5A);
    }
  }
  FrameDecoder decoder;
  const auto decoded = decode_all(stream, decoder);
  // Garbage can spoil no real frame; at worst it decodes as a frame of its own, which takes a
  // 1-in-65536 CRC accident on top of a valid layout — none in this seeded stream.
  EXPECT_EQ(decoded, sent);
  EXPECT_GT(decoder.counters().bad_frames + decoder.counters().overlong, 100u);
}

TEST(Protocol, RandomByteStreamsNeverCrashOrHang) {
  std::mt19937_64 rng(3);
  FrameDecoder decoder;
  std::size_t delivered = 0;
  for (int chunk = 0; chunk < 20000; ++chunk) {
    Bytes bytes(rng() % 200);
    const unsigned zero_every = 1 + static_cast<unsigned>(rng() % 400);
    for (auto& b : bytes) b = rng() % zero_every == 0 ? 0 : static_cast<std::uint8_t>(rng());
    std::vector<Packet> out;
    decoder.feed(bytes, out);
    // Whatever the decoder accepts is a packet that encodes to a valid frame again.
    for (const Packet& p : out) EXPECT_EQ(decode_all(encode(p)), std::vector<Packet>{p});
    delivered += out.size();
  }
  const DecoderCounters& c = decoder.counters();
  EXPECT_EQ(c.packets, delivered);
  EXPECT_GT(c.bad_frames, 10000u);
  EXPECT_GT(c.overlong, 100u);
}

TEST(Protocol, FramesWithAValidCrcButAWrongLayoutAreRejected) {
  // Hand-made packets that pass COBS and the CRC: unknown type, short and long bodies.
  const auto frame_of = [](Bytes raw) {
    const std::uint16_t crc = crc16_ccitt(raw);
    raw.push_back(static_cast<std::uint8_t>(crc));
    raw.push_back(static_cast<std::uint8_t>(crc >> 8));
    return cobs_encode(raw);
  };
  EXPECT_FALSE(decode_frame(frame_of({0x7E, 0, 0, 0, 0})));                  // unknown type
  EXPECT_FALSE(decode_frame(frame_of({0x01, 0, 0, 0, 0, 1, 2, 3})));         // short set-point
  EXPECT_FALSE(decode_frame(frame_of({0x02, 0, 0, 0, 0, 9})));               // heartbeat with a body
  EXPECT_FALSE(decode_frame(frame_of({0x83, 0, 0, 0, 0, 1, 40})));           // name longer than allowed
  EXPECT_FALSE(decode_frame(frame_of({0x83, 0, 0, 0, 0, 1, 3, 'a'})));       // name cut short
  EXPECT_FALSE(decode_frame(frame_of({0x02, 0, 0})));                        // header cut short
  EXPECT_TRUE(decode_frame(frame_of({0x02, 0, 0, 0, 0})));                   // the valid heartbeat
}

TEST(Protocol, SequenceGapsWrapAround) {
  EXPECT_EQ(sequence_gap(5, 6), 1);
  EXPECT_EQ(sequence_gap(5, 5), 0);
  EXPECT_EQ(sequence_gap(5, 4), -1);
  EXPECT_EQ(sequence_gap(0xFFFFFFFF, 0), 1);
  EXPECT_EQ(sequence_gap(0xFFFFFFF0, 3), 19);
}

TEST(Protocol, CurrentsAreQuantisedTowardZero) {
  EXPECT_EQ(to_microamps(1.5), 1500000);
  EXPECT_EQ(to_microamps(2.9999999), 2999999);
  EXPECT_EQ(to_microamps(-2.9999999), -2999999);
  EXPECT_EQ(to_microamps(4e-7), 0);
  EXPECT_EQ(to_microamps(std::nan("")), 0);
  EXPECT_EQ(to_microamps(1e12), 2147483647);
  EXPECT_EQ(to_microamps(-1e12), -2147483647 - 1);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> amps(-10.0, 10.0);
  for (int i = 0; i < 10000; ++i) {
    const double a = amps(rng);
    EXPECT_LE(std::abs(from_microamps(to_microamps(a))), std::abs(a));
    EXPECT_LT(std::abs(from_microamps(to_microamps(a)) - a), 1.0001e-6);
  }
  EXPECT_EQ(to_millicelsius(25.0004), 25000);
  EXPECT_EQ(to_millicelsius(-0.0006), -1);
}

}  // namespace
}  // namespace mmc::coil::protocol

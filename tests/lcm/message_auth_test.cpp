// Authenticated safety channels (tools/lab/lcm_bridge/message_auth.hpp): what a receiver with the
// lab's key applies, and what it refuses — a stranger's message, a tampered one, a replayed or
// stale one — and key files that others could read.

#include <sys/stat.h>

#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <mmc/coil_reset_t.hpp>
#include <mmc/field_cmd_t.hpp>

#include "tests/support/temp_dir.hpp"
#include "tests/support/user_error.hpp"
#include "tools/lab/lcm_bridge/message_auth.hpp"

namespace mmc::lcm_bridge {
namespace {

constexpr std::int64_t kNow = 1'800'000'000'000'000;  // µs

field_cmd_t command(std::int64_t seq, const AuthKey& key) {
  field_cmd_t m{};
  m.utime = kNow;
  m.seq = seq;
  m.azimuth = 0.5;
  m.magnitude = 0.003;
  sign(m, key);
  return m;
}

TEST(MessageAuth, TheLabsSignedMessageIsAppliedOnceAndAStrangersNever) {
  const AuthKey lab = AuthKey::generate();
  const AuthKey stranger = AuthKey::generate();
  MessageVerifier verifier(lab);
  EXPECT_EQ(verifier.refusal(command(1, lab), kNow), std::nullopt);
  EXPECT_NE(verifier.refusal(command(2, stranger), kNow)->find("not authenticated"), std::string::npos);
  field_cmd_t unsigned_command = command(3, lab);
  std::fill(std::begin(unsigned_command.mac), std::end(unsigned_command.mac), 0);
  EXPECT_NE(verifier.refusal(unsigned_command, kNow)->find("not authenticated"), std::string::npos);
  field_cmd_t tampered = command(4, lab);
  tampered.magnitude = 0.005;
  EXPECT_NE(verifier.refusal(tampered, kNow)->find("not authenticated"), std::string::npos);
  // A copy of an applied command is refused, as is one stamped far from the receiver's clock.
  EXPECT_NE(verifier.refusal(command(1, lab), kNow)->find("replayed"), std::string::npos);
  EXPECT_NE(verifier.refusal(command(5, lab), kNow + 6'000'000)->find("stale"), std::string::npos);
  EXPECT_NE(verifier.refusal(command(6, lab), kNow - 6'000'000)->find("stale"), std::string::npos);
  EXPECT_EQ(verifier.refusal(command(7, lab), kNow + 4'000'000), std::nullopt);
}

TEST(MessageAuth, OtherMessageTypesAreSignedOverTheirWholeEncoding) {
  const AuthKey lab = AuthKey::generate();
  coil_reset_t reset{};
  reset.utime = kNow;
  reset.seq = 1;
  reset.requested_by = "operator";
  sign(reset, lab);
  coil_reset_t renamed = reset;
  renamed.requested_by = "operatos";
  MessageVerifier verifier(lab);
  EXPECT_NE(verifier.refusal(renamed, kNow), std::nullopt);
  EXPECT_EQ(verifier.refusal(reset, kNow), std::nullopt);
}

TEST(ReplayWindow, TakesReorderedSequenceNumbersOnceAndRefusesOldOnes) {
  ReplayWindow w;
  EXPECT_TRUE(w.accept(100));
  EXPECT_TRUE(w.accept(102));
  EXPECT_TRUE(w.accept(101));  // late, but not seen
  EXPECT_FALSE(w.accept(101));
  EXPECT_FALSE(w.accept(102));
  EXPECT_TRUE(w.accept(200));
  EXPECT_TRUE(w.accept(137));   // 63 behind: still in the window
  EXPECT_FALSE(w.accept(136));  // 64 behind: too old to tell
  EXPECT_FALSE(w.accept(-5));
  EXPECT_TRUE(w.accept(std::numeric_limits<std::int64_t>::max()));
  EXPECT_FALSE(w.accept(std::numeric_limits<std::int64_t>::max()));
  EXPECT_FALSE(w.accept(std::numeric_limits<std::int64_t>::min()));
}

TEST(AuthKey, AKeyFileRoundTripsAndOnlyItsOwnerMayReadIt) {
  const testing::TempDir dir;
  const auto file = dir.path() / "lab.key";
  const AuthKey key = AuthKey::generate();
  key.write(file);
  struct stat info {};
  ASSERT_EQ(stat(file.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u);
  MessageVerifier verifier(AuthKey::read(file));
  EXPECT_EQ(verifier.refusal(command(1, key), kNow), std::nullopt);
  EXPECT_NE(testing::user_error_of([&] { key.write(file); }).find("cannot create the key file"), std::string::npos);

  chmod(file.c_str(), 0644);
  EXPECT_NE(testing::user_error_of([&] { AuthKey::read(file); }).find("others than its owner"), std::string::npos);
  const auto short_key = dir.path() / "short.key";
  std::ofstream(short_key) << "abcd\n";
  chmod(short_key.c_str(), 0600);
  EXPECT_NE(testing::user_error_of([&] { AuthKey::read(short_key); }).find("64 hex digits"), std::string::npos);
  EXPECT_NE(testing::user_error_of([&] { AuthKey::read(dir.path() / "none.key"); }).find("none.key"), std::string::npos);
}

}  // namespace
}  // namespace mmc::lcm_bridge

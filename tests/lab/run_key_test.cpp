// The key of one run of mmcd (tools/lab/daemon/run_key.hpp): the lab's own, or a fresh one in a
// folder only its user can enter, gone with the run.

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <mmc/field_cmd_t.hpp>

#include "tests/support/temp_dir.hpp"
#include "tests/support/user_error.hpp"
#include "tools/lab/daemon/run_key.hpp"

namespace mmc::mmcd {
namespace {

// Whether a command signed with `signer` verifies under the key in `file`.
bool verifies(const lcm_bridge::AuthKey& signer, const std::filesystem::path& file) {
  field_cmd_t m{};
  m.utime = lcm_bridge::wall_utime();
  m.seq = 1;
  lcm_bridge::sign(m, signer);
  lcm_bridge::MessageVerifier verifier(lcm_bridge::AuthKey::read(file));
  return !verifier.refusal(m, m.utime).has_value();
}

TEST(RunKey, WithoutALabKeyAFreshOneLivesInAPrivateFolderForTheRun) {
  std::filesystem::path file;
  {
    const RunKey key(std::nullopt);
    file = key.file();
    struct stat folder {};
    ASSERT_EQ(stat(file.parent_path().c_str(), &folder), 0);
    EXPECT_EQ(folder.st_mode & 0777, 0700u);
    EXPECT_TRUE(verifies(key.key(), file));
    const RunKey other(std::nullopt);
    EXPECT_NE(other.file(), file);
    EXPECT_FALSE(verifies(other.key(), file)) << "two runs made the same key";
  }
  EXPECT_FALSE(std::filesystem::exists(file.parent_path())) << "the run's key outlived it";
}

TEST(RunKey, TheLabsKeyIsReadAndLeftInPlace) {
  const testing::TempDir dir;
  const auto file = dir.path() / "lab.key";
  const lcm_bridge::AuthKey lab = lcm_bridge::AuthKey::generate();
  lab.write(file);
  {
    const RunKey key(file);
    EXPECT_EQ(key.file(), file);
    EXPECT_TRUE(verifies(key.key(), file));
  }
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_NE(testing::user_error_of([&] { RunKey missing(dir.path() / "none.key"); }).find("none.key"), std::string::npos);
}

}  // namespace
}  // namespace mmc::mmcd

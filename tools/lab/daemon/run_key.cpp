#include "tools/lab/daemon/run_key.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/error.hpp"

namespace mmc::mmcd {
namespace {

lcm_bridge::AuthKey fresh_key_in(const std::filesystem::path& file) {
  const lcm_bridge::AuthKey key = lcm_bridge::AuthKey::generate();
  key.write(file);
  return key;
}

}  // namespace

RunKey::OwnFolder::OwnFolder(bool make) {
  if (!make) return;
  std::string pattern = (std::filesystem::temp_directory_path() / "mmcd-key-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {  // mode 0700
    throw UserError("mmcd: cannot make a private folder for the run's key: " + std::string(std::strerror(errno)));
  }
  path = pattern;
}

RunKey::OwnFolder::~OwnFolder() {
  if (path.empty()) return;
  std::error_code ignored;
  std::filesystem::remove_all(path, ignored);
}

RunKey::RunKey(const std::optional<std::filesystem::path>& lab_key_file)
    : own_folder_(!lab_key_file),
      file_(lab_key_file ? *lab_key_file : own_folder_.path / "run.key"),
      key_(lab_key_file ? lcm_bridge::AuthKey::read(file_) : fresh_key_in(file_)) {}

}  // namespace mmc::mmcd

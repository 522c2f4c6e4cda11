#pragma once
// The key that authenticates one run of the lab (docs/security.md): the lab's own `auth_key`,
// or a fresh one in a folder only this user can enter, removed with the object — so that only
// this daemon and the nodes it starts can command the coils.

#include <filesystem>
#include <optional>

#include "tools/lab/lcm_bridge/message_auth.hpp"

namespace mmc::mmcd {

class RunKey {
 public:
  /// Reads `lab_key_file`, or makes a fresh key when there is none. Throws UserError.
  explicit RunKey(const std::optional<std::filesystem::path>& lab_key_file);
  RunKey(const RunKey&) = delete;
  RunKey& operator=(const RunKey&) = delete;

  const lcm_bridge::AuthKey& key() const { return key_; }
  /// The key's file, for the nodes' --auth-key.
  const std::filesystem::path& file() const { return file_; }

 private:
  /// A folder removed with everything in it when the object goes (none for the lab's key).
  struct OwnFolder {
    std::filesystem::path path;
    explicit OwnFolder(bool make);
    ~OwnFolder();
    OwnFolder(const OwnFolder&) = delete;
    OwnFolder& operator=(const OwnFolder&) = delete;
  };
  OwnFolder own_folder_;
  std::filesystem::path file_;
  lcm_bridge::AuthKey key_;
};

}  // namespace mmc::mmcd

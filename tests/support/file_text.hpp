#pragma once
// The whole content of a file as a string, for tests that compare or search files.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mmc::testing {

inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace mmc::testing

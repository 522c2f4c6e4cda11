// The include direction of the modules, checked on every source file so that the layering holds
// without a reviewer: core <- sim, vision, coil_driver <- planner (on core and sim) <- tools, and
// LCM (liblcm, the generated mmc/ types) only in tools. Tests and benchmarks of a module follow
// the module's rule; tests/ itself is never included from a module.

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/temp_dir.hpp"

namespace mmc {
namespace {

struct Layer {
  std::set<std::string> modules;    // the repository folders it may include from
  std::set<std::string> forbidden;  // the first part of third-party include paths it must not use
};

const std::map<std::string, Layer>& layers() {
  static const std::map<std::string, Layer> kLayers = {
      {"core", {{"core"}, {"box2d", "opencv2", "apriltag", "lcm", "mmc", "nlopt", "sodium.h"}}},
      {"sim", {{"core", "sim"}, {"lcm", "mmc", "nlopt", "sodium.h"}}},
      {"vision", {{"core", "vision"}, {"box2d", "lcm", "mmc", "nlopt", "sodium.h"}}},
      {"coil_driver", {{"core", "coil_driver"}, {"box2d", "opencv2", "apriltag", "lcm", "mmc", "nlopt", "sodium.h"}}},
      {"planner", {{"core", "sim", "planner"}, {"box2d", "opencv2", "apriltag", "lcm", "mmc", "sodium.h"}}},
      {"tools", {{"core", "sim", "vision", "coil_driver", "planner", "tools"}, {}}},
  };
  return kLayers;
}

// What the first include path component names: a repository folder, or a third-party path.
std::string first_part(const std::string& path) { return path.substr(0, path.find('/')); }

// Every include of `file` that its layer does not allow, one line each.
std::string violations(const std::string& module, const std::filesystem::path& file) {
  static const std::regex kInclude(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  static const std::set<std::string> kFolders = {"core", "sim", "vision", "coil_driver", "planner", "tools",
                                                 "lcm_types", "tests"};
  const Layer& layer = layers().at(module);
  std::ifstream in(file);
  std::string line;
  std::ostringstream out;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::smatch m;
    if (!std::regex_search(line, m, kInclude)) continue;
    const std::string part = first_part(m[2].str());
    const bool folder = m[1] == "\"" && kFolders.contains(part) && m[2].str().find('/') != std::string::npos;
    if ((folder && !layer.modules.contains(part)) || (!folder && layer.forbidden.contains(part))) {
      out << file.string() << ":" << number << ": " << module << " includes " << m[2].str() << "\n";
    }
  }
  return out.str();
}

TEST(IncludeLayers, EveryModuleIncludesOnlyTheLayersBelowIt) {
  const std::filesystem::path root(MMC_SOURCE_DIR);
  std::string found;
  int files = 0;
  for (const auto& [module, layer] : layers()) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root / module)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
      found += violations(module, entry.path());
      ++files;
    }
  }
  EXPECT_GT(files, 150) << "the source folders were not found under " << root;
  EXPECT_EQ(found, "") << "includes against the layering:\n" << found;
}

TEST(IncludeLayers, AnIncludeAgainstTheLayeringIsFound) {
  const testing::TempDir dir;
  const std::filesystem::path file = dir.path() / "probe.hpp";
  std::ofstream(file) << "#pragma once\n#include \"core/geometry.hpp\"\n#include \"planner/tcsa_graph.hpp\"\n"
                      << "  #  include <lcm/lcm-cpp.hpp>\n#include <vector>\n";
  const std::string core = violations("core", file);
  EXPECT_NE(core.find(":3: core includes planner/tcsa_graph.hpp"), std::string::npos) << core;
  EXPECT_NE(core.find(":4: core includes lcm/lcm-cpp.hpp"), std::string::npos) << core;
  EXPECT_EQ(core.find(":2:"), std::string::npos) << core;
  EXPECT_EQ(core.find(":5:"), std::string::npos) << core;
  EXPECT_EQ(violations("planner", file).find("tcsa_graph"), std::string::npos);
  EXPECT_EQ(violations("tools", file), "");
}

}  // namespace
}  // namespace mmc

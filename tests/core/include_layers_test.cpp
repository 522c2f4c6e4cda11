// The include direction of the modules, checked on every source file so that the layering holds
// without a reviewer: core <- sim, vision, coil_driver <- planner (on core and sim) <- tools, and
// LCM (liblcm, the generated mmc/ types) only in tools. Inside tools: lab <- analysis <- app (the
// lab runtime knows no analysis and no executable). Tests and benchmarks of a module follow the
// module's rule; tests/ itself is never included from a module.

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
      {"tools/lab", {{"core", "sim", "vision", "coil_driver", "planner", "tools/lab"}, {}}},
      {"tools/analysis", {{"core", "sim", "vision", "coil_driver", "planner", "tools/lab", "tools/analysis"}, {}}},
      {"tools/app",
       {{"core", "sim", "vision", "coil_driver", "planner", "tools/lab", "tools/analysis", "tools/app"}, {}}},
  };
  return kLayers;
}

// What an include path names first: a repository folder (tools/ with its layer), or a
// third-party path.
std::string first_part(const std::string& path) {
  const std::size_t slash = path.find('/');
  if (path.compare(0, slash, "tools") != 0 || slash == std::string::npos) return path.substr(0, slash);
  return path.substr(0, path.find('/', slash + 1));
}

// Every include of `file` that its layer does not allow, one line each.
std::string violations(const std::string& module, const std::filesystem::path& file) {
  static const std::regex kInclude(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  static const std::set<std::string> kFolders = {"core", "sim", "vision", "coil_driver", "planner",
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
    const bool folder = m[1] == "\"" && m[2].str().find('/') != std::string::npos &&
                        (kFolders.contains(part) || part.starts_with("tools"));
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
  EXPECT_EQ(violations("tools/app", file), "");
  std::ofstream(file) << "#include \"tools/lab/node/node_loop.hpp\"\n#include \"tools/app/cli/arg_parser.hpp\"\n"
                      << "#include \"tools/mmcd/daemon.hpp\"\n";
  const std::string lab = violations("tools/lab", file);
  EXPECT_EQ(lab.find(":1:"), std::string::npos) << lab;
  EXPECT_NE(lab.find(":2: tools/lab includes tools/app/cli/arg_parser.hpp"), std::string::npos) << lab;
  EXPECT_NE(lab.find(":3: tools/lab includes tools/mmcd/daemon.hpp"), std::string::npos) << lab << " (no such layer)";
  EXPECT_EQ(violations("tools/app", file).find(":2:"), std::string::npos);
}

}  // namespace
}  // namespace mmc

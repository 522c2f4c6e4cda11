// `mmc tcsa` and `mmc generate` end to end: output, files, determinism and bad arguments.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/json_io.hpp"
#include "core/structures.hpp"
#include "tests/support/mmc_command.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc {
namespace {

using ::testing::HasSubstr;

using testing::run_mmc;

const std::filesystem::path kExamples = testing::example_targets();

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MmcTcsa, PrintsNodesAndEdges) {
  // Hand counts: the checkerboard 2x2 square has 12 nodes and 22 edges, the T-tetromino 8 and 12.
  const auto square = run_mmc({"tcsa", "--target", (kExamples / "square.json").string()});
  ASSERT_EQ(square.exit_code, 0) << square.err;
  EXPECT_EQ(nlohmann::json::parse(square.out), nlohmann::json({{"nodes", 12}, {"edges", 22}}));
  const auto t = run_mmc({"tcsa", "--target", (kExamples / "t_tetromino.json").string()});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(nlohmann::json::parse(t.out), nlohmann::json({{"nodes", 8}, {"edges", 12}}));
}

TEST(MmcTcsa, ListsTheTwoCutsOfTheTarget) {
  const auto r = run_mmc({"tcsa", "--target", (kExamples / "square.json").string(), "--two-cuts"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["nodes"], 12);
  ASSERT_EQ(j["two_cuts"].size(), 6u);
  int corner_cuts = 0;
  for (const auto& cut : j["two_cuts"]) {
    ASSERT_EQ(cut["pieces"].size(), 2u);
    EXPECT_EQ(cut["pieces"][0]["cubes"].size() + cut["pieces"][1]["cubes"].size(), 4u);
    EXPECT_EQ(cut["face_pairs"].size(), 2u);
    EXPECT_EQ(cut["picture"].size(), 2u);
    if (cut["pieces"][1]["cubes"].size() == 1 || cut["pieces"][0]["cubes"].size() == 1) ++corner_cuts;
  }
  EXPECT_EQ(corner_cuts, 4);
}

TEST(MmcTcsa, InvalidTargetsAndMissingOptionsExitTwo) {
  testing::TempDir dir;
  const auto path = dir.path() / "rr.json";
  std::ofstream(path) << R"({"cubes": [{"x": 0, "y": 0, "type": "red"}, {"x": 1, "y": 0, "type": "red"}]})";
  const auto invalid = run_mmc({"tcsa", "--target", path.string()});
  EXPECT_EQ(invalid.exit_code, 2);
  EXPECT_THAT(invalid.err, HasSubstr(path.string()));
  EXPECT_THAT(invalid.err, HasSubstr("not a valid polyomino"));
  const auto too_large = run_mmc({"tcsa", "--target", (kExamples / "square.json").string(), "--max-edges", "10"});
  EXPECT_EQ(too_large.exit_code, 2);
  EXPECT_THAT(too_large.err, HasSubstr("more than 10 edges"));
  const auto missing = run_mmc({"tcsa"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("--target"));
}

// A document mmc printed, which must state `format`, without that member.
nlohmann::json stated_document(const std::string& text, const std::string& format) {
  nlohmann::json doc = nlohmann::json::parse(text);
  EXPECT_EQ(doc.value("format", ""), format);
  doc.erase("format");
  return doc;
}

TEST(MmcGenerate, TargetFileIsValidAndDeterministic) {
  testing::TempDir dir;
  const auto a = dir.path() / "a.json";
  const auto b = dir.path() / "b.json";
  ASSERT_EQ(run_mmc({"generate", "target", "--cubes", "12", "--red", "5", "--seed", "9", "--out", a.string()}).exit_code, 0);
  ASSERT_EQ(run_mmc({"generate", "target", "--cubes", "12", "--red", "5", "--seed", "9", "--out", b.string()}).exit_code, 0);
  EXPECT_EQ(file_text(a), file_text(b));
  const Target t = read_target_file(a);
  EXPECT_EQ(t.shape.size(), 12u);
  EXPECT_EQ(t.shape.count(CubeType::kRed), 5u);
  EXPECT_TRUE(t.shape.is_valid());
  EXPECT_EQ(t.name, "random n=12 red=5 seed=9");
  // To standard output without --out, and red defaults to half.
  const auto out = run_mmc({"generate", "target", "--cubes", "7", "--seed", "1"});
  ASSERT_EQ(out.exit_code, 0) << out.err;
  const auto j = stated_document(out.out, "target/1");
  EXPECT_EQ(target_from_json(JsonReader(j, "stdout")).shape.count(CubeType::kRed), 3u);
}

TEST(MmcGenerate, ConfigFileHoldsTheTargetsCubesInTheWorkspace) {
  testing::TempDir dir;
  const auto config = dir.path() / "c.json";
  const auto r = run_mmc({"generate", "config", "--target", (kExamples / "plus.json").string(), "--workspace",
                      "40x30", "--seed", "5", "--cube-radius", "0.001", "--no-contacts", "--out",
                      config.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Configuration c = read_configuration_file(config);
  EXPECT_DOUBLE_EQ(c.workspace.width, 0.040);
  EXPECT_DOUBLE_EQ(c.workspace.height, 0.030);
  EXPECT_DOUBLE_EQ(c.cube_radius, 0.001);
  ASSERT_EQ(c.cubes.size(), 5u);
  EXPECT_EQ(find_structures(c).size(), 5u);
  const Target plus = read_target_file(kExamples / "plus.json");
  for (std::size_t i = 0; i < c.cubes.size(); ++i) EXPECT_EQ(c.cubes[i].type, plus.shape.cells()[i].type);
  // The default workspace is 50x50 r_C with r_C = 0.5 mm.
  const auto d = run_mmc({"generate", "config", "--target", (kExamples / "plus.json").string(), "--seed", "5"});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const Configuration dc = configuration_from_json(JsonReader(stated_document(d.out, "configuration/1"), "stdout"));
  EXPECT_DOUBLE_EQ(dc.workspace.width, 0.025);
  EXPECT_DOUBLE_EQ(dc.cube_radius, 0.0005);
}

TEST(MmcGenerate, NamedShapes) {
  const auto r = run_mmc({"generate", "shape", "10x1", "--colouring", "columns"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Target t = target_from_json(JsonReader(stated_document(r.out, "target/1"), "stdout"));
  EXPECT_EQ(t.shape.bounding_box().height(), 10);
  EXPECT_EQ(t.shape.count(CubeType::kRed), 10u);
  EXPECT_EQ(t.name, "10x1 columns");
}

TEST(MmcGenerate, BadRequestsExitTwoAndSayWhy) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"generate"}, "usage: mmc generate KIND"},
      {{"generate", "planet"}, "unknown kind \"planet\""},
      {{"generate", "target", "--cubes", "3", "--red", "4", "--seed", "1"}, "between 0 and the number of cubes (3)"},
      {{"generate", "target", "--cubes", "3"}, "--seed S is required"},
      {{"generate", "target", "--cubes", "3", "--seed", "-2"}, "--seed must be at least 0, got -2"},
      {{"generate", "shape", "Q"}, "unknown shape \"Q\""},
      {{"generate", "shape", "C", "--colouring", "rows"}, "--colouring must be checkerboard or columns"},
      {{"generate", "config", "--target", (kExamples / "plus.json").string(), "--seed", "1", "--workspace", "3x3"},
       "no room for cube"},
      {{"generate", "config", "--target", (kExamples / "plus.json").string(), "--seed", "1", "--cube-radius", "0"},
       "--cube-radius must be within [1e-05, 0.1]"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_mmc(args);
    EXPECT_EQ(r.exit_code, 2) << args.back();
    EXPECT_THAT(r.err, HasSubstr(message));
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

}  // namespace
}  // namespace mmc

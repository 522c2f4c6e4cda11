// A seeded mutation fuzzer for every file mmc reads: each example file, mutated a few hundred
// times (as text: bytes flipped, spans cut or repeated, JSON tokens and extreme numbers put in,
// the text cut short; as a JSON document: a value made extreme, ill-typed or removed), goes
// through its reader. Every input must be read or refused with a UserError —
// what the command line reports as bad input, exit 2 — never crash the test or throw anything
// else (exit 70). The same for LCM logs through the log reader, and for logs whose messages
// are damaged through what reads their contents. The inputs run are printed.

#include <gtest/gtest.h>
#include <mmc/field_cmd_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/sim_truth_t.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "coil_driver/calibration_fit.hpp"
#include "coil_driver/calibration_file.hpp"
#include "coil_driver/coil_config.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/structures.hpp"
#include <nlohmann/json.hpp>
#include "planner/portable_random.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "tools/analysis/calibration/log_fit_problem.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_log/event_log.hpp"
#include "tools/lab/lcm_log/log_export.hpp"
#include "tools/lab/lcm_log/log_summary.hpp"
#include "vision/vision_config.hpp"
#include "vision/vision_json.hpp"

namespace mmc {
namespace {

namespace fs = std::filesystem;
using Reader = std::function<void(const fs::path&)>;

const fs::path kExamples = fs::path(MMC_SOURCE_DIR) / "tools/examples";

constexpr std::array<const char*, 24> kTokens = {
    "\"", "{", "}", "[", "]", ",", ":", "-1", "0", "-0", "1e309", "-1e309", "1e308", "1e-320", "NaN",
    "null", "true", "\"\"", "2147483648", "-2147483649", "9007199254740993", "{}", "[]", "\"\\u0000\""};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// One to three mutations of `text`.
std::string mutate(std::string text, std::mt19937_64& rng) {
  const auto pick = [&](std::size_t n) { return static_cast<std::size_t>(planner::uniform_index(rng, n)); };
  const int count = 1 + static_cast<int>(pick(3));
  for (int k = 0; k < count && !text.empty(); ++k) {
    const std::size_t at = pick(text.size());
    switch (pick(6)) {
      case 0: text[at] = static_cast<char>(pick(256)); break;
      case 1: text.erase(at, 1 + pick(8)); break;
      case 2: text.insert(at, kTokens[pick(kTokens.size())]); break;
      case 3: {  // a number replaced by an extreme one
        const std::size_t digit = text.find_first_of("0123456789", at);
        if (digit == std::string::npos) break;
        const std::size_t end = text.find_first_not_of("0123456789.eE+-", digit);
        text.replace(digit, (end == std::string::npos ? text.size() : end) - digit, kTokens[7 + pick(13)]);
        break;
      }
      case 4: text.resize(at); break;
      case 5: text.insert(at, text.substr(at, 1 + pick(40))); break;
    }
  }
  return text;
}

// Every value's place in a JSON document.
void collect(const nlohmann::json& j, const nlohmann::json::json_pointer& at, std::vector<nlohmann::json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) collect(value, at / key, out);
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k) collect(j[k], at / k, out);
  }
}

// The document with one value replaced by an extreme or ill-typed one, or removed: past the
// parser, into the checks of every field.
std::string mutate_json(nlohmann::json doc, std::mt19937_64& rng) {
  const auto pick = [&](std::size_t n) { return static_cast<std::size_t>(planner::uniform_index(rng, n)); };
  std::vector<nlohmann::json::json_pointer> places;
  collect(doc, nlohmann::json::json_pointer(), places);
  const nlohmann::json::json_pointer at = places[1 + pick(places.size() - 1)];
  const std::array<nlohmann::json, 14> values = {1e308, -1e308, -1, 0, 1e-300, 2147483648.0, -2147483649.0,
                                                 1e18, "x", nullptr, true, nlohmann::json::array(),
                                                 nlohmann::json::object(), std::string(300, 'z')};
  if (pick(5) == 0) {
    doc[at.parent_pointer()].is_object() ? static_cast<void>(doc[at.parent_pointer()].erase(at.back()))
                                         : static_cast<void>(doc[at] = nullptr);
  } else {
    doc[at] = values[pick(values.size())];
  }
  return doc.dump();
}

struct FuzzCount {
  int inputs = 0;
  int read = 0;
  int refused = 0;
};

// Mutates `file` (a copy in `dir`, next to copies of the files it names) `n` times through
// `reader`: read, or refused with a UserError, nothing else.
FuzzCount fuzz_file(const fs::path& dir, const fs::path& file, const Reader& reader, int n, std::uint64_t seed) {
  for (const fs::directory_entry& e : fs::directory_iterator(file.parent_path())) {
    if (e.is_regular_file()) fs::copy_file(e.path(), dir / e.path().filename(), fs::copy_options::overwrite_existing);
  }
  const std::string original = read_text(file);
  const bool json = file.extension() == ".json";
  const nlohmann::json doc = json ? nlohmann::json::parse(original) : nlohmann::json();
  const fs::path target = dir / file.filename();
  std::mt19937_64 rng(planner::derive_seed(seed, file.filename().string()));
  FuzzCount count;
  reader(target);  // the example itself is read
  for (int k = 0; k < n; ++k) {
    // Half the inputs are mutated as text, half as JSON documents.
    const std::string input = json && k % 2 ? mutate_json(doc, rng) : mutate(original, rng);
    write_text(target, input);
    ++count.inputs;
    try {
      reader(target);
      ++count.read;
    } catch (const UserError&) {
      ++count.refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ", input " << k << ": " << e.what() << "\n--- input ---\n" << input;
      return count;
    }
  }
  write_text(target, original);
  return count;
}

TEST(ReaderFuzz, EveryMutatedExampleFileIsReadOrRefusedAsBadInput) {
  const std::vector<std::pair<fs::path, Reader>> files = {
      {"targets/domino.json", [](const fs::path& p) { read_target_file(p); }},
      {"targets/plus.json", [](const fs::path& p) { read_target_file(p); }},
      {"targets/checker_3x3.json", [](const fs::path& p) { read_target_file(p); }},
      {"configurations/two_cubes.json", [](const fs::path& p) { read_configuration_file(p); }},
      {"configurations/render_demo.json", [](const fs::path& p) { read_configuration_file(p); }},
      {"motions/walk_and_turn.json", [](const fs::path& p) { read_motions_file(p); }},
      {"lab/sim_lab.json", [](const fs::path& p) { lab::read_lab_config(p); }},
      {"lab/sim_lab_lab_like.json", [](const fs::path& p) { lab::read_lab_config(p); }},
      {"lab/vision.json", [](const fs::path& p) { vision::read_vision_config(p); }},
      {"lab/tags.json", [](const fs::path& p) { vision::read_tag_table_file(p); }},
      {"lab/calibration.json", [](const fs::path& p) { vision::read_calibration_file(p); }},
      {"lab/camera_setup.json", [](const fs::path& p) { vision::read_calibration_setup(p); }},
      {"lab/coils.json", [](const fs::path& p) { coil::read_coil_driver_config(p); }},
      {"vision/vision_lcm.json", [](const fs::path& p) { vision::read_vision_config(p); }},
      {"vision/vision_replay.json", [](const fs::path& p) { vision::read_vision_config(p); }},
      {"coils/coils.json", [](const fs::path& p) { coil::read_coil_driver_config(p); }},
      {"coils/samples.csv", [](const fs::path& p) { coil::read_calibration_csv(p); }},
  };
  FuzzCount total;
  for (const auto& [name, reader] : files) {
    const testing::TempDir dir;
    const FuzzCount c = fuzz_file(dir.path(), kExamples / name, reader, 300, 1);
    std::printf("%-34s %4d inputs: %4d read, %4d refused\n", name.c_str(), c.inputs, c.read, c.refused);
    total.inputs += c.inputs;
    total.read += c.read;
    total.refused += c.refused;
  }
  std::printf("%d mutated files, %d read, %d refused as bad input, 0 crashes\n", total.inputs, total.read,
              total.refused);
  EXPECT_EQ(total.inputs, 300 * static_cast<int>(files.size()));
  EXPECT_GT(total.read, total.inputs / 20);  // not all refused by the parser: the checks are reached
}

TEST(ReaderFuzz, EveryMutatedLogIsReadOrRefusedAsBadInput) {
  const testing::TempDir dir;
  const fs::path log = dir.path() / "run.lcm";
  {
    lcm_log::EventLogWriter writer(log);
    for (int k = 0; k < 20; ++k) {
      const std::string payload = "payload " + std::to_string(k) + std::string(static_cast<std::size_t>(k), 'x');
      writer.write(1000 * k, k % 2 ? "MMC_STATE" : "MMC_FIELD_CMD", payload.data(), payload.size());
    }
  }
  const std::string original = read_text(log);
  std::mt19937_64 rng(2);
  int inputs = 0;
  int refused = 0;
  std::int64_t events = 0;
  for (int k = 0; k < 2000; ++k) {
    write_text(log, mutate(original, rng));
    ++inputs;
    try {
      lcm_log::EventLogReader reader(log);
      while (const auto event = reader.next()) {
        ASSERT_LE(event->data.size(), original.size());
        ++events;
      }
    } catch (const UserError&) {
      ++refused;
    }
  }
  std::printf("%d mutated logs: %lld events read, %d refused as not a log, 0 crashes\n", inputs,
              static_cast<long long>(events), refused);
  EXPECT_GT(events, 0);
}

// A run's messages, each of its events then hit by a few random bytes with probability 0.3:
// the summary (and its text), the export and the calibration's reading of the log pass over
// what does not decode or convert and never throw anything but UserError, nor hang on a
// damaged structure.
TEST(ReaderFuzz, LogsOfDamagedMessagesAreSummarisedExportedAndReadForAFit) {
  const testing::TempDir dir;
  Configuration c;
  c.workspace = {0.02, 0.02};
  c.cube_radius = 0.001;
  c.cubes = {{CubeType::kRed, {{0.005, 0.005}, 0.0}, std::nullopt},
             {CubeType::kBlue, {{0.005, 0.007}, 0.0}, std::nullopt},
             {CubeType::kRed, {{0.015, 0.015}, 0.0}, std::nullopt}};
  std::vector<lcm_log::LogEvent> run;
  const auto add = [&](const std::string& channel, const auto& message) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
    message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    run.push_back({1000 * static_cast<std::int64_t>(run.size()), channel, bytes});
  };
  for (int k = 0; k < 8; ++k) {
    field_cmd_t field{};
    field.seq = k;
    field.azimuth = 0.1 * k;
    field.elevation = static_cast<std::int8_t>(k % 3);
    add("MMC_FIELD_CMD", field);
    add("MMC_STATE", lcm_bridge::to_lcm(c, find_structures(c), {1000 * k, k}));
    heartbeat_t beat{};
    beat.node = "mmcd";
    beat.message = "executing step " + std::to_string(k);
    add("MMC_HEARTBEAT", beat);
  }
  plan_t plan{};
  plan.success = true;
  plan.failure = "none";
  plan.motions = {lcm_bridge::to_lcm(Rotate{0.5}), lcm_bridge::to_lcm(PivotWalk{0.3, 2})};
  plan.num_motions = 2;
  add("MMC_PLAN", plan);
  sim_truth_t truth{};
  truth.state = lcm_bridge::to_lcm(c, find_structures(c), {9000, 9});
  add("MMC_SIM_TRUTH", truth);

  std::mt19937_64 rng(3);
  const auto pick = [&](std::size_t n) { return static_cast<std::size_t>(planner::uniform_index(rng, n)); };
  const fs::path log = dir.path() / "run.lcm";
  int refused = 0;
  for (int k = 0; k < 300; ++k) {
    {
      lcm_log::EventLogWriter writer(log);
      for (lcm_log::LogEvent e : run) {
        if (pick(10) < 3) {
          for (int b = 0; b < 3; ++b) e.data[pick(e.data.size())] = static_cast<std::uint8_t>(pick(256));
        }
        writer.write(e.timestamp, e.channel, e.data.data(), e.data.size());
      }
    }
    const lcm_log::LogSummary summary = lcm_log::summarize_log(log);
    std::ostringstream text;
    lcm_log::print_summary(text, summary);
    lcm_log::ExportOptions options;
    options.format = lcm_log::ExportFormat::kJsonLines;
    options.out_dir = dir.path() / "export";
    lcm_log::export_log(log, options);
    try {
      calibration::fit_problem_from_log(log);
    } catch (const UserError&) {
      ++refused;  // e.g. no complete state before the motions began
    }
  }
  std::printf("300 logs of damaged messages summarised and exported; %d refused for a fit\n", refused);
}

}  // namespace
}  // namespace mmc

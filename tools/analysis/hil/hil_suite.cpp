#include "tools/analysis/hil/hil_suite.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/file_format.hpp"
#include "core/json_reader.hpp"
#include "planner/instance_generators.hpp"
#include "planner/portable_random.hpp"
#include "planner/tcsa_graph.hpp"
#include "sim/simulator.hpp"

namespace mmc::hil {
namespace {

std::filesystem::path absolute_beside(const std::filesystem::path& file, const std::string& name) {
  const std::filesystem::path p(name);
  return std::filesystem::absolute(p.is_absolute() ? p : file.parent_path() / p);
}

// A random start of the target's cubes in the lab's workspace that the planner can start from:
// once the cubes within magnet reach of each other have joined (as they do before any motion),
// its structures are a node of the target's assembly graph. Seeded; the first good draw wins.
Configuration plannable_start(const HilInstance& instance, const nlohmann::json& vision) {
  planner::RandomConfigurationOptions options;
  options.workspace = {vision.at("workspace").at("width").get<double>(), vision.at("workspace").at("height").get<double>()};
  options.cube_radius = vision.at("cube_radius").get<double>();
  options.allow_contacts = false;
  const planner::TcsaGraph graph(instance.target.shape);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const Configuration start = planner::random_configuration(
        instance.target.shape, options, planner::derive_seed(instance.seed, "start/" + std::to_string(attempt)));
    sim::Simulator settling(start);
    settling.advance(3.0);
    if (graph.contains(settling.shapes())) return start;
  }
  throw UserError(instance.key() + ": no start of 100 drawn settles into a node of the target's assembly graph");
}

}  // namespace

std::string HilInstance::key() const {
  return "hil/" + profile + "/n=" + std::to_string(cubes) + "/" + std::to_string(sample) + "/seed=" +
         std::to_string(base_seed);
}

std::vector<HilInstance> hil_instances(const std::vector<std::filesystem::path>& profiles, const std::vector<int>& sizes,
                                       int samples, std::uint64_t base_seed) {
  std::vector<HilInstance> instances;
  for (const std::filesystem::path& lab : profiles) {
    if (!std::filesystem::is_regular_file(lab)) throw UserError(lab.string() + ": no such lab file");
    for (const int n : sizes) {
      if (n < 2 || n > 16) throw UserError("a hardware-in-the-loop target has 2 to 16 cubes, not " + std::to_string(n));
      for (int sample = 0; sample < samples; ++sample) {
        HilInstance i;
        i.profile = lab.stem().string();
        i.lab = lab;
        i.cubes = n;
        i.sample = sample;
        i.base_seed = base_seed;
        i.seed = planner::derive_seed(base_seed, "hil/n=" + std::to_string(n) + "/" + std::to_string(sample));
        i.target = {planner::random_target(n, n / 2, i.seed), "random n=" + std::to_string(n)};
        instances.push_back(std::move(i));
      }
    }
  }
  return instances;
}

std::filesystem::path write_instance_lab(const HilInstance& instance, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  nlohmann::json lab = read_json_document(instance.lab, {formats::kLab});
  const std::filesystem::path vision_file = absolute_beside(instance.lab, lab.at("vision").get<std::string>());
  nlohmann::json vision = read_json_document(vision_file, {formats::kVision});
  const nlohmann::json profile_tags = read_json_document(absolute_beside(vision_file, vision.at("tag_table").get<std::string>()), {formats::kTagTable});
  // The target's cubes, in its cell order, as tags 0..n−1 of the profile's family.
  nlohmann::json tags = {{"family", profile_tags.at("family")}, {"cubes", nlohmann::json::array()}};
  const std::vector<Cell>& cells = instance.target.shape.cells();
  for (std::size_t k = 0; k < cells.size(); ++k) {
    tags["cubes"].push_back({{"tag", k}, {"type", std::string(to_string(cells[k].type))}});
  }
  write_json_document(dir / "tags.json", formats::kTagTable, tags);
  vision["tag_table"] = (std::filesystem::absolute(dir) / "tags.json").string();
  vision["calibration"] = absolute_beside(vision_file, vision.at("calibration").get<std::string>()).string();
  write_json_document(dir / "vision.json", formats::kVision, vision);
  lab["vision"] = (std::filesystem::absolute(dir) / "vision.json").string();
  if (lab.contains("coils")) lab["coils"] = absolute_beside(instance.lab, lab["coils"].get<std::string>()).string();
  if (lab.contains("sim_params") && lab["sim_params"].is_string()) {
    lab["sim_params"] = absolute_beside(instance.lab, lab["sim_params"].get<std::string>()).string();
  }
  nlohmann::json& table = lab.at("table");
  if (table.contains("physics") && table["physics"].is_string()) {
    table["physics"] = absolute_beside(instance.lab, table["physics"].get<std::string>()).string();
  }
  write_json_document(dir / "start.json", formats::kConfiguration, to_json(plannable_start(instance, vision)));
  table["initial"] = {{"configuration", (std::filesystem::absolute(dir) / "start.json").string()}};
  write_json_document(dir / "lab.json", formats::kLab, lab);
  return dir / "lab.json";
}

}  // namespace mmc::hil

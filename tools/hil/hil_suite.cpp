#include "tools/hil/hil_suite.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json_reader.hpp"
#include "planner/instance_generators.hpp"
#include "planner/portable_random.hpp"

namespace mmc::hil {
namespace {

std::filesystem::path absolute_beside(const std::filesystem::path& file, const std::string& name) {
  const std::filesystem::path p(name);
  return std::filesystem::absolute(p.is_absolute() ? p : file.parent_path() / p);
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
        i.seed = planner::derive_seed(base_seed, i.key());
        i.target = {planner::random_target(n, n / 2, i.seed), "random n=" + std::to_string(n)};
        instances.push_back(std::move(i));
      }
    }
  }
  return instances;
}

std::filesystem::path write_instance_lab(const HilInstance& instance, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  nlohmann::json lab = read_json_file(instance.lab);
  const std::filesystem::path vision_file = absolute_beside(instance.lab, lab.at("vision").get<std::string>());
  nlohmann::json vision = read_json_file(vision_file);
  const nlohmann::json profile_tags = read_json_file(absolute_beside(vision_file, vision.at("tag_table").get<std::string>()));
  // The target's cubes, in its cell order, as tags 0..n−1 of the profile's family.
  nlohmann::json tags = {{"family", profile_tags.at("family")}, {"cubes", nlohmann::json::array()}};
  const std::vector<Cell>& cells = instance.target.shape.cells();
  for (std::size_t k = 0; k < cells.size(); ++k) {
    tags["cubes"].push_back({{"tag", k}, {"type", std::string(to_string(cells[k].type))}});
  }
  write_json_file(dir / "tags.json", tags);
  vision["tag_table"] = (std::filesystem::absolute(dir) / "tags.json").string();
  vision["calibration"] = absolute_beside(vision_file, vision.at("calibration").get<std::string>()).string();
  write_json_file(dir / "vision.json", vision);
  lab["vision"] = (std::filesystem::absolute(dir) / "vision.json").string();
  if (lab.contains("coils")) lab["coils"] = absolute_beside(instance.lab, lab["coils"].get<std::string>()).string();
  if (lab.contains("sim_params") && lab["sim_params"].is_string()) {
    lab["sim_params"] = absolute_beside(instance.lab, lab["sim_params"].get<std::string>()).string();
  }
  nlohmann::json& table = lab.at("table");
  if (table.contains("physics") && table["physics"].is_string()) {
    table["physics"] = absolute_beside(instance.lab, table["physics"].get<std::string>()).string();
  }
  table["initial"] = {{"random_seed", instance.seed}, {"allow_contacts", false}};
  write_json_file(dir / "lab.json", lab);
  return dir / "lab.json";
}

}  // namespace mmc::hil

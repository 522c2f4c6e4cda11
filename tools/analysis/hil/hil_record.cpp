#include "tools/analysis/hil/hil_record.hpp"

#include "core/file_format.hpp"

namespace mmc::hil {

nlohmann::ordered_json to_json(const HilRecord& r) {
  const HilInstance& i = r.instance;
  return {{"format", format_tag(formats::kHilRecord)},
          {"key", i.key()},
          {"kind", "hil"},
          {"mmc_version", r.mmc_version},
          {"profile", i.profile},
          {"n", i.cubes},
          {"sample", i.sample},
          {"base_seed", i.base_seed},
          {"seed", i.seed},
          {"timeout_s", r.timeout_s},
          {"assembled", r.assembled},
          {"truth_structures", r.truth_structures},
          {"believed_assembled", r.believed_assembled},
          {"lab_time_s", r.lab_time_s},
          {"wall_time_s", r.wall_time_s},
          {"plans", r.plans},
          {"replans", r.replans},
          {"local_replans", r.local_replans},
          {"separations", r.separations},
          {"stale_plans", r.stale_plans},
          {"messages", r.messages},
          {"exit_code", r.exit_code},
          {"failure", r.failure.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.failure)},
          {"target", mmc::to_json(i.target)}};
}

bool is_hil_record(const nlohmann::json& line) {
  return line.is_object() && line.contains("kind") && line["kind"] == "hil";
}

HilRecord hil_record_from_json(const JsonReader& in) {
  in.expect_keys({"key", "kind", "profile", "n", "sample", "base_seed", "seed", "timeout_s", "assembled",
                  "truth_structures", "believed_assembled", "lab_time_s", "wall_time_s", "plans", "replans",
                  "local_replans", "stale_plans", "messages", "exit_code", "failure", "target"},
                 {"format", "separations", "mmc_version"});
  check_format(in, {formats::kHilRecord});
  if (in.at("kind").string() != "hil") in.at("kind").fail("expected \"hil\"");
  HilRecord r;
  if (in.has("mmc_version")) r.mmc_version = in.at("mmc_version").string();
  HilInstance& i = r.instance;
  const auto count = [](const JsonReader& v) {
    const int n = v.int32();
    if (n < 0) v.fail("a count must not be negative");
    return n;
  };
  const auto seed = [](const JsonReader& v) {
    const std::int64_t s = v.integer();
    if (s < 0) v.fail("a seed must not be negative");
    return static_cast<std::uint64_t>(s);
  };
  i.profile = in.at("profile").string();
  i.cubes = count(in.at("n"));
  i.sample = count(in.at("sample"));
  i.base_seed = seed(in.at("base_seed"));
  i.seed = seed(in.at("seed"));
  i.target = target_from_json(in.at("target"));
  const std::string key = in.at("key").string();
  if (key != i.key()) in.at("key").fail("\"" + key + "\" is not the key of the run the line describes (\"" + i.key() + "\")");
  r.timeout_s = in.at("timeout_s").positive_number();
  r.assembled = in.at("assembled").boolean();
  r.truth_structures = in.at("truth_structures").string();
  r.believed_assembled = in.at("believed_assembled").boolean();
  r.lab_time_s = in.at("lab_time_s").non_negative_number();
  r.wall_time_s = in.at("wall_time_s").non_negative_number();
  r.plans = count(in.at("plans"));
  r.replans = count(in.at("replans"));
  r.local_replans = count(in.at("local_replans"));
  r.stale_plans = count(in.at("stale_plans"));
  if (const auto v = in.find("separations")) r.separations = count(*v);
  r.messages = in.at("messages").integer();
  r.exit_code = in.at("exit_code").int32();
  const JsonReader failure = in.at("failure");
  r.failure = failure.json().is_null() ? "" : failure.string();
  if (r.assembled != r.failure.empty()) failure.fail(r.assembled ? "an assembled run has no failure" : "a failed run needs its reason");
  return r;
}

}  // namespace mmc::hil

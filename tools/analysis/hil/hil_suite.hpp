#pragma once
// The hardware-in-the-loop suite: closed-loop runs of mmcd on simulated tables that are not the
// planner's model, judged by the simulator's truth (MMC_SIM_TRUTH), never by what the daemon
// believes. How well instances can be solved in practice is the question the lab software
// exists to answer; this suite answers it for the lab loop as a whole.
//
// An instance is a lab profile (a lab file such as tools/examples/lab/sim_lab_lab_like.json) ×
// a target size n × a sample: a random target of n cubes (n_red = ⌊n/2⌋), and the profile's lab
// with those cubes in its tag table and a random start, both drawn from seeds that depend only
// on the base seed, n and the sample — not on the profile, so that every table of a suite gets
// the same problems and profiles compare run by run (on labs of the same workspace).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.hpp"

namespace mmc::hil {

struct HilInstance {
  std::string profile;           // the lab file's name without its extension
  std::filesystem::path lab;     // the profile's lab file
  int cubes = 0;                 // n
  int sample = 0;
  std::uint64_t base_seed = 1;
  std::uint64_t seed = 0;        // of the target and the start: the same for every profile
  Target target;

  /// "hil/sim_lab_lab_like/n=6/3/seed=1": stable and unique, the resume key of results files.
  std::string key() const;
  bool operator==(const HilInstance&) const = default;
};

/// The instances of `profiles` × `sizes` × `samples`, in that nesting order. Throws UserError
/// for a profile that is not a lab file or a size below 2.
std::vector<HilInstance> hil_instances(const std::vector<std::filesystem::path>& profiles, const std::vector<int>& sizes,
                                       int samples, std::uint64_t base_seed);

/// The lab of `instance` in `dir`: the profile's lab file with the target's cubes in a tag table
/// of their own and a random start (start.json) drawn from the instance's seed among the starts
/// the planner can begin from — once the cubes within magnet reach have joined, the structures
/// are a node of the target's assembly graph (a start that is not measures the generator, not
/// the loop) — every other file of the profile named by its absolute path. Returns the lab file.
std::filesystem::path write_instance_lab(const HilInstance& instance, const std::filesystem::path& dir);

}  // namespace mmc::hil

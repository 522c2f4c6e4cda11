#include "planner/join_departure.hpp"

#include <algorithm>
#include <cassert>
#include <vector>

namespace mmc::planner {
namespace {

// The index of the structure holding each cube.
std::vector<std::size_t> owners(const std::vector<Structure>& structures, std::size_t cubes) {
  std::vector<std::size_t> owner(cubes, 0);
  for (std::size_t s = 0; s < structures.size(); ++s) {
    for (const int cube : structures[s].cubes) owner[static_cast<std::size_t>(cube)] = s;
  }
  return owner;
}

}  // namespace

std::string_view to_string(JoinDeparture departure) {
  switch (departure) {
    case JoinDeparture::kNone: return "as planned";
    case JoinDeparture::kMissed: return "missed";
    case JoinDeparture::kWrongFaces: return "at other faces";
    case JoinDeparture::kExtraJoin: return "with a bystander";
    case JoinDeparture::kWrongPartner: return "with another partner";
    case JoinDeparture::kBrokeApart: return "a structure broke apart";
  }
  return "?";
}

JoinDeparture classify_departure(const Configuration& planned, const Configuration& actual, int cube_a, int cube_b,
                                 const ConnectionTolerance& tolerance) {
  assert(planned.cubes.size() == actual.cubes.size());
  const std::vector<Structure> want = find_structures(planned, tolerance);
  const std::vector<Structure> got = find_structures(actual, tolerance);
  const std::size_t n = planned.cubes.size();
  const std::vector<std::size_t> want_of = owners(want, n);
  const std::vector<std::size_t> got_of = owners(got, n);
  // Cubes together that the plan keeps apart, and cubes apart that it puts together.
  bool merged = false;
  bool split = false;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      merged = merged || (got_of[i] == got_of[j] && want_of[i] != want_of[j]);
      split = split || (got_of[i] != got_of[j] && want_of[i] == want_of[j]);
    }
  }
  const bool paired = got_of[static_cast<std::size_t>(cube_a)] == got_of[static_cast<std::size_t>(cube_b)];
  if (merged) return paired ? JoinDeparture::kExtraJoin : JoinDeparture::kWrongPartner;
  if (split) return paired ? JoinDeparture::kBrokeApart : JoinDeparture::kMissed;
  // The same partition: every structure must have its planned shape.
  const bool same_shapes = std::all_of(got.begin(), got.end(), [&](const Structure& s) {
    return s.shape == want[want_of[static_cast<std::size_t>(s.cubes.front())]].shape;
  });
  return same_shapes ? JoinDeparture::kNone : JoinDeparture::kWrongFaces;
}

}  // namespace mmc::planner

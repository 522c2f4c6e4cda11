#pragma once
// How a join ends on a table that is not the model: the end of a local plan played from a
// state a little off, against the end the plan gives (planner/local_planner.hpp).
//
// The kinds differ in what the closed loop can do about them. A join that missed can be walked
// on; one at other faces, with a third structure or with the wrong partner leaves structures the
// assembly graph may not hold, which only hands can take apart.

#include <string_view>

#include "core/configuration.hpp"
#include "core/structures.hpp"

namespace mmc::planner {

enum class JoinDeparture {
  kNone,          // the same structures, of the same shapes, as planned
  kMissed,        // the pair is still apart, and nothing joined that the plan keeps apart
  kWrongFaces,    // the same structures as planned, but one has another shape
  kExtraJoin,     // the pair joined, and so did cubes the plan keeps apart
  kWrongPartner,  // the pair is apart, and cubes the plan keeps apart joined
  kBrokeApart,    // the pair joined, but a structure of the plan came apart
};
std::string_view to_string(JoinDeparture departure);

/// How `actual` departs from `planned`, the ends of a local plan joining the structures of
/// cubes `cube_a` and `cube_b` (indices into both configurations, which hold the same cubes).
JoinDeparture classify_departure(const Configuration& planned, const Configuration& actual, int cube_a, int cube_b,
                                 const ConnectionTolerance& tolerance = {});

}  // namespace mmc::planner

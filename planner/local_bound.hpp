#pragma once
// A lower bound on the cost and on the steps of every plan of a local problem, from the
// geometry alone (docs/architecture.md, "Local planner").
//
// The argument. Every structure turns with the field about its own centre of mass, so a
// rotation leaves the distance |c| between the two centres of mass as it is. The join puts
// two cubes in contact, so it ends at some |c*| ≤ Z below, and only these change |c|:
// * a walking cycle of angle α moves each free structure S by 2·sin(α/2)·|a_S| at right
//   angles to its pivot axis a_S; both move in the same field, so the pair's distance changes by
//   at most 2·sin(α/2)·|u|, u = a_A − a_B (in the cube frame); with one of them held by a wall,
//   by 2·sin(α/2)·max(|a_A|, |a_B|);
// * a rotation, only by pushing a structure off a wall: its corners move at most
//   R_S = ρ_S + √2 per radian (lengths in r_C; ρ_S: the farthest cube centre from the centre
//   of mass), and at most R_S in one rotation;
// * magnets and contacts, only while some cube pair is within the magnets' reach d_m, that is
//   at |c| ≤ Z = ρ_A + ρ_B + d_m: the stretch below Z can come for free.
// So D = max(0, |c0| − Z) must be walked. A wall acts on S only once S's
// centre of mass came within R_S of it. Per radian of cost a cycle moves at most
// 2·sin(α/2)/(2α) ≤ 1/2 times the lengths above; a rotation at most 1 times its length. Hence
//   without a wall:                cost ≥ D / (|u|/2);
//   first touching one at cost T:  cost ≥ T + (D − T·|u|/2) / v,  v = max(|u|/2, |a_A|/2,
//                                  |a_B|/2, R_A + R_B), which grows with T, so T = T_wall,
//                                  the least cost for either structure to reach a wall;
// and the bound is the smaller of the two. Steps follow the same argument with the lengths of
// one cycle at the largest α a plan may use, and R_A + R_B per rotation.
// The simulator's cycles run a little beyond 2·sin(α/2)·|a| (sim/sim_params.hpp, friction), so
// every walking length is taken kWalkMargin longer. Rotation cost has no bound here: a plan
// may need none. tests/planner/local_bound_test.cpp checks the bound against exhaustive search.

#include "core/configuration.hpp"
#include "planner/local_planner.hpp"
#include "sim/sim_params.hpp"

namespace mmc::planner {

/// How much farther than 2·sin(α/2)·|a| one simulated walking cycle may carry a structure.
inline constexpr double kWalkMargin = 1.10;

struct LocalBound {
  double cost = 0.0;         // rad: no plan of the problem costs less
  int steps = 0;             // no plan has fewer rotations plus cycles
  double distance = 0.0;     // r_C: change of |c| no magnet can make, D above
  bool needs_wall = false;   // |u| = 0: the pair's distance changes only at a wall
};

/// The bound for joining `request`'s faces from `start`, for plans whose walking angles are at
/// most `alpha_max` (rad, for the steps). Zero for requests plan_local refuses.
LocalBound local_lower_bound(const Configuration& start, const LocalRequest& request, double alpha_max,
                             const sim::SimParams& sim_params = {});

}  // namespace mmc::planner

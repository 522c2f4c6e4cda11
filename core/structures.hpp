#pragma once
// Connections and structures derived from cube poses.
//
// Two cubes are connected when a face of one touches the opposite face of the other (centres
// 2·r_C apart along that face's normal, within a tolerance), their headings agree, and the two
// magnets attract. Structures are the connected components, each with grid coordinates: the
// polyomino it forms and which cube sits in which cell. The simulator, the vision pipeline and
// the planner all derive structures with these functions, so they agree on what a workspace
// holds.

#include <optional>
#include <vector>

#include "core/configuration.hpp"
#include "core/polyomino.hpp"
#include "core/polyomino_multiset.hpp"

namespace mmc {

struct ConnectionTolerance {
  /// Largest distance between a cube's centre and where a touching neighbour's centre would
  /// be, as a fraction of r_C.
  double position = 0.25;
  /// Largest heading difference of two connected cubes, rad.
  double heading = radians(10.0);
};

/// Cube `b` touches face `face_a` of cube `a` (and so `a` touches the opposite face of `b`).
struct Connection {
  int a = 0;
  Face face_a = Face::kNorth;
  int b = 0;
  bool operator==(const Connection&) const = default;
};

/// The face of `a` that `b` is connected to, if any.
std::optional<Face> connected_face(const CubeState& a, const CubeState& b, double cube_radius,
                                   const ConnectionTolerance& tolerance);

/// Every connection of a configuration, each pair once with a < b, sorted.
std::vector<Connection> find_connections(const Configuration& config,
                                         const ConnectionTolerance& tolerance = {});

struct Structure {
  Polyomino shape;
  std::vector<int> cubes;      // cube indices, ascending
  std::vector<GridPos> cells;  // cells[k]: where cubes[k] sits in `shape`
  Pose2 frame;                 // world pose of the shape frame (centre of cell (0, 0))

  /// The cube in `cell`, or −1.
  int cube_at(GridPos cell) const;
  /// The cell of `cube`; the cube must belong to this structure.
  GridPos cell_of(int cube) const;
  bool contains_cube(int cube) const;
  /// World position of the centre of mass.
  Vec2 center_of_mass(double cube_radius) const;
};

/// Groups cubes into structures along `connections`; every cube is in exactly one structure.
/// Structures are ordered by their smallest cube index.
std::vector<Structure> find_structures(const Configuration& config,
                                       const std::vector<Connection>& connections);
std::vector<Structure> find_structures(const Configuration& config,
                                       const ConnectionTolerance& tolerance = {});

/// The shapes of `structures`, as a multiset.
PolyominoMultiset shapes_of(const std::vector<Structure>& structures);

/// Index of the structure holding `cube`, or −1.
int structure_of(const std::vector<Structure>& structures, int cube);

}  // namespace mmc

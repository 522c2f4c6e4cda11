#include "tools/lab/lcm_bridge/convert.hpp"

#include <stdexcept>
#include <string>

#include "core/overloaded.hpp"

namespace mmc::lcm_bridge {
namespace {

grid_cell_t cell_to_lcm(const Cell& cell) {
  grid_cell_t c;
  c.x = cell.pos.x;
  c.y = cell.pos.y;
  c.type = to_lcm(cell.type);
  return c;
}

}  // namespace

std::int8_t to_lcm(CubeType type) {
  return type == CubeType::kRed ? cube_state_t::TYPE_RED : cube_state_t::TYPE_BLUE;
}

CubeType cube_type_from_lcm(std::int8_t type) {
  if (type == cube_state_t::TYPE_RED) return CubeType::kRed;
  if (type == cube_state_t::TYPE_BLUE) return CubeType::kBlue;
  throw std::invalid_argument("unknown cube type code " + std::to_string(type));
}

std::int8_t to_lcm(Elevation elevation) {
  switch (elevation) {
    case Elevation::kNeutral: return field_cmd_t::ELEVATION_NEUTRAL;
    case Elevation::kSouthUp: return field_cmd_t::ELEVATION_SOUTH_UP;
    case Elevation::kNorthUp: return field_cmd_t::ELEVATION_NORTH_UP;
  }
  return field_cmd_t::ELEVATION_NEUTRAL;
}

Elevation elevation_from_lcm(std::int8_t elevation) {
  switch (elevation) {
    case field_cmd_t::ELEVATION_NEUTRAL: return Elevation::kNeutral;
    case field_cmd_t::ELEVATION_SOUTH_UP: return Elevation::kSouthUp;
    case field_cmd_t::ELEVATION_NORTH_UP: return Elevation::kNorthUp;
    case field_cmd_t::ELEVATION_EXPLICIT:
      throw std::invalid_argument("elevation code ELEVATION_EXPLICIT names no pivot posture");
  }
  throw std::invalid_argument("unknown elevation code " + std::to_string(elevation));
}

workspace_state_t to_lcm(const Configuration& config, const std::vector<Structure>& structures,
                         Stamp stamp) {
  workspace_state_t m;
  m.utime = stamp.utime;
  m.seq = stamp.seq;
  m.width = config.workspace.width;
  m.height = config.workspace.height;
  m.cube_radius = config.cube_radius;
  m.field_azimuth = config.field.azimuth;
  m.elevation = to_lcm(config.field.elevation);
  for (std::size_t i = 0; i < config.cubes.size(); ++i) {
    const CubeState& c = config.cubes[i];
    cube_state_t s;
    s.id = static_cast<std::int32_t>(i);
    s.type = to_lcm(c.type);
    s.x = c.pose.position.x();
    s.y = c.pose.position.y();
    s.theta = c.pose.theta;
    const Twist2 v = c.velocity.value_or(Twist2{});
    s.vx = v.linear.x();
    s.vy = v.linear.y();
    s.omega = v.angular;
    s.age = 0;
    s.misses = 0;
    s.quality = 1.0;
    m.cubes.push_back(s);
  }
  m.num_cubes = static_cast<std::int32_t>(m.cubes.size());
  for (const Structure& st : structures) {
    structure_t s;
    for (std::size_t k = 0; k < st.cubes.size(); ++k) {
      s.cells.push_back(cell_to_lcm(Cell{st.cells[k], st.shape.find(st.cells[k])->type}));
      s.cubes.push_back(st.cubes[k]);
    }
    s.num_cells = static_cast<std::int32_t>(s.cells.size());
    m.structures.push_back(s);
  }
  m.num_structures = static_cast<std::int32_t>(m.structures.size());
  return m;
}

Configuration configuration_from_lcm(const workspace_state_t& state) {
  Configuration c;
  c.workspace = {state.width, state.height};
  c.cube_radius = state.cube_radius;
  c.field = {state.field_azimuth, elevation_from_lcm(state.elevation)};
  for (const cube_state_t& s : state.cubes) {
    c.cubes.push_back({cube_type_from_lcm(s.type), Pose2{{s.x, s.y}, s.theta},
                       Twist2{{s.vx, s.vy}, s.omega}});
  }
  return c;
}

PolyominoMultiset shapes_from_lcm(const workspace_state_t& state) {
  PolyominoMultiset shapes;
  for (const structure_t& s : state.structures) {
    std::vector<Cell> cells;
    for (const grid_cell_t& c : s.cells) cells.push_back({{c.x, c.y}, cube_type_from_lcm(c.type)});
    Polyomino shape(std::move(cells));
    // A structure is cubes joined face to face; anything else is a damaged message.
    if (!shape.is_connected()) throw std::invalid_argument("structure_t: its cells are not connected");
    shapes.add(std::move(shape));
  }
  return shapes;
}

goal_t to_lcm(const Target& target, Stamp stamp) {
  goal_t g{};
  g.utime = stamp.utime;
  g.seq = stamp.seq;
  g.name = target.name;
  g.strategy = "";
  g.timeout_s = 0.0;
  for (const Cell& c : target.shape.cells()) g.cells.push_back(cell_to_lcm(c));
  g.num_cells = static_cast<std::int32_t>(g.cells.size());
  return g;
}

Target target_from_lcm(const goal_t& goal) {
  std::vector<Cell> cells;
  for (const grid_cell_t& c : goal.cells) cells.push_back({{c.x, c.y}, cube_type_from_lcm(c.type)});
  return {Polyomino(std::move(cells)), goal.name};
}

motion_t to_lcm(const Motion& motion) {
  motion_t m{};
  std::visit(Overloaded{
                 [&](const Rotate& r) {
                   m.kind = motion_t::KIND_ROTATE;
                   m.angle = r.angle;
                 },
                 [&](const PivotWalk& w) {
                   m.kind = motion_t::KIND_PIVOT_WALK;
                   m.angle = w.alpha;
                   m.cycles = w.cycles;
                 },
                 [&](const Wait& w) {
                   m.kind = motion_t::KIND_WAIT;
                   m.seconds = w.seconds;
                 },
                 [&](const SetElevation& e) {
                   m.kind = motion_t::KIND_ELEVATION;
                   m.elevation = to_lcm(e.elevation);
                 },
             },
             motion);
  return m;
}

Motion motion_from_lcm(const motion_t& m) {
  switch (m.kind) {
    case motion_t::KIND_PIVOT_WALK: return PivotWalk{m.angle, m.cycles};
    case motion_t::KIND_WAIT: return Wait{m.seconds};
    case motion_t::KIND_ELEVATION: return SetElevation{elevation_from_lcm(m.elevation)};
    case motion_t::KIND_ROTATE: return Rotate{m.angle};
  }
  throw std::invalid_argument("motion_t: unknown kind " + std::to_string(m.kind));
}

}  // namespace mmc::lcm_bridge

#include "sim/simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <tuple>

#include <box2d/box2d.h>

#include "core/error.hpp"
#include "sim/magnets.hpp"
#include "sim/neighbor_grid.hpp"
#include "sim/table_friction.hpp"

namespace mmc::sim {
namespace {

// Internal units: r_C = 1, cube mass = 1 (sim/sim_params.hpp).
constexpr double kCubeMass = 1.0;
constexpr double kCubeInertia = kCubeMass * (2.0 * 2.0 + 2.0 * 2.0) / 12.0;  // square of side 2
constexpr double kWallThickness = 4.0;

// Sets the Coulomb friction of each new contact: cube–wall or cube–cube.
class ContactFriction : public b2ContactListener {
 public:
  ContactFriction(double cube_cube, double cube_wall) : cube_cube_(cube_cube), cube_wall_(cube_wall) {}
  void BeginContact(b2Contact* contact) override {
    const bool wall = contact->GetFixtureA()->GetBody()->GetType() == b2_staticBody ||
                      contact->GetFixtureB()->GetBody()->GetType() == b2_staticBody;
    contact->SetFriction(static_cast<float>(wall ? cube_wall_ : cube_cube_));
  }

 private:
  double cube_cube_;
  double cube_wall_;
};

bool before(const Connection& a, const Connection& b) {
  return std::tie(a.a, a.b, a.face_a) < std::tie(b.a, b.b, b.face_a);
}

// A connection held rigidly: a weld joint in every step's Box2D world, with what it carried
// in the last one.
struct Bond {
  Connection connection;
  double force = 0.0;   // reaction of the last step
  double torque = 0.0;
};

// A cube's pose and velocity as a Box2D body holds them.
struct BodyState {
  b2Vec2 position{0.0f, 0.0f};
  float angle = 0.0f;
  b2Vec2 velocity{0.0f, 0.0f};
  float angular_velocity = 0.0f;
};

struct Cooldown {
  int a = 0;
  int b = 0;
  std::int64_t until = 0;  // step count from which the pair may bond again
};

// Half the diagonal of a cube (r_C = 1): no point of a cube is farther from its centre.
const double kHalfDiagonal = std::sqrt(2.0);
// Extra room when deciding which cubes could touch something within one step.
constexpr double kContactMargin = 0.05;
// A cube whose corners move farther than this in one step (r_C) could pass into a wall or another
// cube before its contacts act: such steps run Box2D's time-of-impact pass with the cube as a
// bullet. Friction keeps ordinary motion far below it (at most 0.16 r_C a step in the planner's
// and the lab's tests).
constexpr double kTunnellingStep = 0.5;

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

}  // namespace

struct Simulator::Impl {
  Impl(const Configuration& snapshot, const SimParams& p)
      : params(p),
        cube_radius(snapshot.cube_radius),
        workspace(snapshot.workspace),
        width(snapshot.workspace.width / snapshot.cube_radius),
        height(snapshot.workspace.height / snapshot.cube_radius),
        field(snapshot.field),
        rebond_steps(std::max<std::int64_t>(1, whole_periods(p.bonds.rebond_delay, 1.0 / p.time_step))),
        grid(width, height, p.magnet.critical_distance),
        friction_listener(p.friction.cube_cube, p.friction.cube_wall) {
    for (const CubeState& c : snapshot.cubes) load_cube(c);
    if (!p.per_cube.empty() && p.per_cube.size() != snapshot.cubes.size()) {
      throw UserError("simulator parameters: per_cube describes " + std::to_string(p.per_cube.size()) +
                      " cubes, the configuration holds " + std::to_string(snapshot.cubes.size()));
    }
    magnet_scale.assign(snapshot.cubes.size(), 1.0);
    friction_scale.assign(snapshot.cubes.size(), 1.0);
    for (std::size_t i = 0; i < p.per_cube.size(); ++i) {
      magnet_scale[i] = p.per_cube[i].magnet;
      friction_scale[i] = p.per_cube[i].friction;
    }
    for (const BondCooldown& c : snapshot.bond_cooldowns) cooldowns.push_back({c.a, c.b, c.steps});
    read_state();
    update_connections();
    update_bonds();
    events.clear();  // connections present at load were not made by the simulation
  }

  // The state is kept in floats, as a Box2D body holds it, so that a snapshot (doubles) reloads
  // exactly; the doubles the force model works with are read from it after every step.
  void load_cube(const CubeState& c) {
    BodyState b;
    b.position.Set(static_cast<float>(c.pose.position.x() / cube_radius), static_cast<float>(c.pose.position.y() / cube_radius));
    b.angle = static_cast<float>(c.pose.theta);
    if (c.velocity) {
      b.velocity.Set(static_cast<float>(c.velocity->linear.x() / cube_radius),
                     static_cast<float>(c.velocity->linear.y() / cube_radius));
      b.angular_velocity = static_cast<float>(c.velocity->angular);
    }
    state.push_back(b);
    types.push_back(c.type);
  }

  // The Box2D part of a step, in a world made for this step alone: the cubes that could touch
  // a wall or another cube, or are bonded, with their new velocities; walls when needed; a
  // weld per bond. Box2D keeps caches across steps (contact order, warm starts, its tree), so
  // a world that lives on would make the future depend on the past beyond the state; a fresh
  // one makes every step a function of the state alone, and a snapshot the whole state. The
  // other cubes move freely, integrated as Box2D integrates a body without contacts.
  void move_cubes() {
    const std::size_t n = state.size();
    const float h = static_cast<float>(params.time_step);
    in_world.assign(n, false);
    bool near_wall = false;
    for (const Bond& b : bonds) {
      in_world[static_cast<std::size_t>(b.connection.a)] = true;
      in_world[static_cast<std::size_t>(b.connection.b)] = true;
    }
    const auto reach = [&](std::size_t i) { return kHalfDiagonal + kContactMargin + new_velocities[i].linear.norm() * h; };
    for (const auto& [i, j] : pairs) {
      const auto si = static_cast<std::size_t>(i);
      const auto sj = static_cast<std::size_t>(j);
      if ((positions[sj] - positions[si]).norm() < reach(si) + reach(sj)) in_world[si] = in_world[sj] = true;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double r = reach(i);
      const Vec2& p = positions[i];
      if (p.x() < r || p.y() < r || p.x() > width - r || p.y() > height - r) in_world[i] = near_wall = true;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (in_world[i]) continue;
      // As b2Island::Solve moves a body on its own: c += h·v, a += h·ω, in floats.
      BodyState& b = state[i];
      b.velocity.Set(static_cast<float>(new_velocities[i].linear.x()), static_cast<float>(new_velocities[i].linear.y()));
      b.angular_velocity = static_cast<float>(new_velocities[i].angular);
      b.position += h * b.velocity;
      b.angle += h * b.angular_velocity;
    }
    if (std::none_of(in_world.begin(), in_world.end(), [](bool b) { return b; })) return;
    bodies_fast.assign(n, false);
    bool any_fast = false;
    for (std::size_t i = 0; i < n; ++i) {
      const Twist2& v = new_velocities[i];
      bodies_fast[i] = in_world[i] && (v.linear.norm() + kHalfDiagonal * std::abs(v.angular)) * h > kTunnellingStep;
      any_fast = any_fast || bodies_fast[i];
    }
    world.emplace(b2Vec2(0.0f, 0.0f));
    world->SetAllowSleeping(false);
    // Friction caps ordinary speeds, so the costly time-of-impact pass runs only in the steps
    // that need it; without it a cube flung by strong magnets ends up inside a wall.
    world->SetContinuousPhysics(any_fast);
    world->SetContactListener(&friction_listener);
    if (near_wall) add_walls();
    bodies.assign(n, nullptr);
    for (std::size_t i = 0; i < n; ++i) {
      if (in_world[i]) bodies[i] = add_body(i);
    }
    joints.clear();
    for (const Bond& b : bonds) joints.push_back(weld(b.connection));
    world->Step(h, params.velocity_iterations, params.position_iterations);
    for (std::size_t i = 0; i < n; ++i) {
      const b2Body* b = bodies[i];
      if (b) state[i] = {b->GetPosition(), b->GetAngle(), b->GetLinearVelocity(), b->GetAngularVelocity()};
    }
    const auto inv_h = static_cast<float>(1.0 / params.time_step);
    for (std::size_t k = 0; k < bonds.size(); ++k) {
      bonds[k].force = joints[k]->GetReactionForce(inv_h).Length();
      bonds[k].torque = std::abs(joints[k]->GetReactionTorque(inv_h));
    }
    world.reset();
  }

  void add_walls() {
    b2BodyDef def;
    def.type = b2_staticBody;
    b2Body* walls = world->CreateBody(&def);
    const auto w = static_cast<float>(width);
    const auto h = static_cast<float>(height);
    const auto t = static_cast<float>(kWallThickness);
    const std::array<std::array<float, 4>, 4> boxes = {{
        {w / 2, -t / 2, w / 2 + t, t / 2},     // south: centre x, y, half width, half height
        {w / 2, h + t / 2, w / 2 + t, t / 2},  // north
        {-t / 2, h / 2, t / 2, h / 2 + t},     // west
        {w + t / 2, h / 2, t / 2, h / 2 + t},  // east
    }};
    for (const auto& b : boxes) {
      b2PolygonShape shape;
      shape.SetAsBox(b[2], b[3], b2Vec2(b[0], b[1]), 0.0f);
      walls->CreateFixture(&shape, 0.0f);
    }
  }

  b2Body* add_body(std::size_t i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = state[i].position;
    def.angle = state[i].angle;
    def.linearVelocity.Set(static_cast<float>(new_velocities[i].linear.x()),
                           static_cast<float>(new_velocities[i].linear.y()));
    def.angularVelocity = static_cast<float>(new_velocities[i].angular);
    def.bullet = bodies_fast[i];
    b2Body* body = world->CreateBody(&def);
    // Shrink the box by Box2D's skin so that the collision surface is exactly r_C out.
    b2PolygonShape shape;
    const float half = 1.0f - b2_polygonRadius;
    shape.SetAsBox(half, half);
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.density = 1.0f;
    fixture.restitution = 0.0f;
    body->CreateFixture(&fixture);
    b2MassData mass;
    mass.mass = static_cast<float>(kCubeMass);
    mass.center.SetZero();
    mass.I = static_cast<float>(kCubeInertia);
    body->SetMassData(&mass);
    return body;
  }

  void read_state() {
    const std::size_t n = state.size();
    positions.resize(n);
    angles.resize(n);
    velocities.resize(n);
    norths.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const BodyState& b = state[i];
      positions[i] = {b.position.x, b.position.y};
      angles[i] = b.angle;
      velocities[i] = {{b.velocity.x, b.velocity.y}, b.angular_velocity};
      norths[i] = face_direction(Face::kNorth, angles[i]);
    }
    grid.find_pairs(positions, pairs);
  }

  // Connections among the near pairs, the events against the previous set, and each cube's
  // structure and grid row (for the pivot rows).
  void update_connections() {
    previous.swap(connections);
    connections.clear();
    const double reach = 2.0 + params.connection.position;
    for (const auto& [i, j] : pairs) {
      const auto si = static_cast<std::size_t>(i);
      const auto sj = static_cast<std::size_t>(j);
      if ((positions[sj] - positions[si]).squaredNorm() > reach * reach) continue;
      const CubeState a{types[si], {positions[si], angles[si]}, std::nullopt};
      const CubeState b{types[sj], {positions[sj], angles[sj]}, std::nullopt};
      if (const auto face = connected_face(a, b, 1.0, params.connection)) connections.push_back({i, *face, j});
    }
    std::sort(connections.begin(), connections.end(), before);
    record_events();
    label_rows();
  }

  // Breaks the bonds that carry more than the magnets hold (or whose faces parted), bonds the
  // new connections, and groups the cubes that move rigidly together.
  void update_bonds() {
    const double max_force = bond_force_limit();
    const double max_torque = bond_torque_limit();
    std::erase_if(cooldowns, [&](const Cooldown& c) { return c.until <= steps; });
    std::vector<Bond> kept;
    kept.reserve(bonds.size());
    for (const Bond& b : bonds) {
      const bool touching = std::binary_search(connections.begin(), connections.end(), b.connection, before);
      if (touching && b.force <= max_force && b.torque <= max_torque) {
        kept.push_back(b);
        continue;
      }
      if (touching) break_bond(b.connection);
    }
    bonds.swap(kept);
    // New bonds, kept in connection order.
    std::vector<Bond> merged;
    merged.reserve(connections.size());
    std::size_t k = 0;
    for (const Connection& c : connections) {
      while (k < bonds.size() && before(bonds[k].connection, c)) merged.push_back(bonds[k++]);
      if (k < bonds.size() && !before(c, bonds[k].connection)) {
        merged.push_back(bonds[k++]);
        continue;
      }
      const bool waiting = std::any_of(cooldowns.begin(), cooldowns.end(),
                                       [&](const Cooldown& r) { return r.a == c.a && r.b == c.b; });
      if (!waiting) merged.push_back({c});
    }
    while (k < bonds.size()) merged.push_back(bonds[k++]);
    bonds.swap(merged);
    group_bonded();
  }

  // A weld at the ideal relative pose: B's opposite face on A's face, headings equal (up to
  // whole turns, which Box2D's unwrapped angles may differ by).
  b2Joint* weld(const Connection& c) {
    b2Body* a = bodies[static_cast<std::size_t>(c.a)];
    b2Body* b = bodies[static_cast<std::size_t>(c.b)];
    const Vec2 n = face_normal(c.face_a);
    b2WeldJointDef def;
    def.bodyA = a;
    def.bodyB = b;
    def.localAnchorA.Set(static_cast<float>(n.x()), static_cast<float>(n.y()));
    def.localAnchorB.Set(static_cast<float>(-n.x()), static_cast<float>(-n.y()));
    const double turns = std::round((b->GetAngle() - a->GetAngle()) / (2.0 * kPi));
    def.referenceAngle = static_cast<float>(turns * 2.0 * kPi);
    def.collideConnected = false;
    return world->CreateJoint(&def);
  }

  void group_bonded() {
    const auto n = static_cast<int>(positions.size());
    bond_group.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) bond_group[static_cast<std::size_t>(i)] = i;
    for (const Bond& b : bonds) {
      const int ra = find_root(bond_group, b.connection.a);
      const int rb = find_root(bond_group, b.connection.b);
      bond_group[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
    for (int i = 0; i < n; ++i) bond_group[static_cast<std::size_t>(i)] = find_root(bond_group, i);
    // Members of each group, listed by root: group_start[root] .. group_start[root + 1].
    group_start.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i) ++group_start[static_cast<std::size_t>(bond_group[static_cast<std::size_t>(i)]) + 1];
    for (std::size_t i = 1; i < group_start.size(); ++i) group_start[i] += group_start[i - 1];
    group_members.resize(static_cast<std::size_t>(n));
    fill.assign(group_start.begin(), group_start.end() - 1);
    for (int i = 0; i < n; ++i) {
      group_members[static_cast<std::size_t>(fill[static_cast<std::size_t>(bond_group[static_cast<std::size_t>(i)])]++)] =
          static_cast<std::size_t>(i);
    }
  }

  double time() const { return static_cast<double>(steps) * params.time_step; }

  void record_events() {
    const double t = time();
    std::size_t p = 0;
    std::size_t c = 0;
    while (p < previous.size() || c < connections.size()) {
      if (c == connections.size() || (p < previous.size() && before(previous[p], connections[c]))) {
        events.push_back({t, previous[p++], false});
      } else if (p == previous.size() || before(connections[c], previous[p])) {
        events.push_back({t, connections[c++], true});
      } else {
        ++p;
        ++c;
      }
    }
  }

  // Breadth first over the connections: structure index and grid row (y in the structure's
  // own frame) of every cube, and per structure its size and top and bottom rows.
  void label_rows() {
    const std::size_t n = positions.size();
    adjacency_start.assign(n + 1, 0);
    for (const Connection& c : connections) {
      ++adjacency_start[static_cast<std::size_t>(c.a) + 1];
      ++adjacency_start[static_cast<std::size_t>(c.b) + 1];
    }
    for (std::size_t i = 1; i <= n; ++i) adjacency_start[i] += adjacency_start[i - 1];
    adjacency.resize(2 * connections.size());
    fill.assign(adjacency_start.begin(), adjacency_start.end() - 1);
    for (const Connection& c : connections) {
      const int dy = face_offset(c.face_a).dy;
      adjacency[static_cast<std::size_t>(fill[static_cast<std::size_t>(c.a)]++)] = {c.b, dy};
      adjacency[static_cast<std::size_t>(fill[static_cast<std::size_t>(c.b)]++)] = {c.a, -dy};
    }
    structure.assign(n, -1);
    row.assign(n, 0);
    structure_size.clear();
    structure_top.clear();
    structure_bottom.clear();
    for (std::size_t seed = 0; seed < n; ++seed) {
      if (structure[seed] >= 0) continue;
      const int id = static_cast<int>(structure_size.size());
      int size = 0;
      int top = 0;
      int bottom = 0;
      queue.assign(1, static_cast<int>(seed));
      structure[seed] = id;
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const auto cube = static_cast<std::size_t>(queue[head]);
        ++size;
        top = std::max(top, row[cube]);
        bottom = std::min(bottom, row[cube]);
        for (int k = adjacency_start[cube]; k < adjacency_start[cube + 1]; ++k) {
          const auto [other, dy] = adjacency[static_cast<std::size_t>(k)];
          const auto o = static_cast<std::size_t>(other);
          if (structure[o] >= 0) continue;
          structure[o] = id;
          row[o] = row[cube] + dy;
          queue.push_back(other);
        }
      }
      structure_size.push_back(size);
      structure_top.push_back(top);
      structure_bottom.push_back(bottom);
    }
    // Cubes in each structure's pivot rows.
    top_count.assign(structure_size.size(), 0);
    bottom_count.assign(structure_size.size(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      const auto s = static_cast<std::size_t>(structure[i]);
      if (row[i] == structure_top[s]) ++top_count[s];
      if (row[i] == structure_bottom[s]) ++bottom_count[s];
    }
  }

  // Where the table holds cube i under the current elevation.
  void table_contacts(std::size_t i, std::vector<TableContact>& out) const {
    out.clear();
    const double gamma = params.friction.rate * kCubeMass * friction_scale[i];
    if (field.elevation == Elevation::kNeutral) {
      out.push_back({Vec2::Zero(), gamma});
      return;
    }
    const double w = params.friction.nominal_fraction;
    out.push_back({Vec2::Zero(), gamma * w});
    const auto s = static_cast<std::size_t>(structure[i]);
    const bool south_up = field.elevation == Elevation::kSouthUp;
    const bool on_edge = row[i] == (south_up ? structure_top[s] : structure_bottom[s]);
    if (!on_edge) return;
    const int contacts = south_up ? top_count[s] : bottom_count[s];
    const double share = static_cast<double>(structure_size[s]) / contacts;
    // The pivot edge is the outer face of the row: north faces when the south pole is up.
    const Vec2 edge = south_up ? norths[i] : Vec2(-norths[i]);
    out.push_back({edge, gamma * share * (1.0 - w)});
  }

  void step() {
    const std::size_t n = positions.size();
    field_north = face_direction(Face::kNorth, field.azimuth);
    // Magnets only matter for cubes near another one.
    magnets.resize(n);
    for (const auto& [i, j] : pairs) {
      for (const int k : {i, j}) {
        const auto c = static_cast<std::size_t>(k);
        magnets[c] = cube_magnets(types[c], positions[c], norths[c], params.magnet.offset);
      }
    }
    // Each rigid group moves as one body. A cube the group could only carry with more force
    // than its bonds hold breaks loose, and the groups are solved again: every round removes
    // a bond, so this ends.
    while (true) {
      accumulate_wrenches();
      overloaded.clear();
      new_velocities.resize(n);
      for (std::size_t g = 0; g < n; ++g) {
        if (bond_group[g] == static_cast<int>(g)) solve_group_velocity(static_cast<int>(g));
      }
      if (overloaded.empty()) break;
      for (int cube : overloaded) release(cube);
      group_bonded();
    }
    move_cubes();
    ++steps;
    read_state();
    update_connections();
    update_bonds();
  }

  // Magnet forces between rigid groups (within one, the bonds carry them) and the alignment
  // torque of every cube.
  void accumulate_wrenches() {
    wrenches.assign(positions.size(), Wrench{});
    for (const auto& [i, j] : pairs) {
      const auto si = static_cast<std::size_t>(i);
      const auto sj = static_cast<std::size_t>(j);
      if (bond_group[si] == bond_group[sj]) continue;
      MagnetParams pair = params.magnet;
      pair.strength *= magnet_scale[si] * magnet_scale[sj];
      add_magnet_forces(magnets[si], positions[si], magnets[sj], positions[sj], pair, wrenches[si], wrenches[sj]);
    }
    for (std::size_t i = 0; i < positions.size(); ++i) {
      wrenches[i].torque += params.alignment.stiffness * magnet_scale[i] * sin_to_field(i);
    }
  }

  // sin and cos of (φ − θ_i) from the unit north vectors: cross and dot, no trigonometry.
  double sin_to_field(std::size_t i) const { return cross(norths[i], field_north); }
  double cos_to_field(std::size_t i) const { return norths[i].dot(field_north); }

  // The pull of two touching face magnets, 2μ/(2·(1 − r_M))⁴, scaled by the break factors.
  static double touching_pull(const MagnetParams& m) {
    const double gap = 2.0 * (1.0 - m.offset);
    return 2.0 * m.strength / (gap * gap * gap * gap);
  }
  double bond_force_limit() const { return params.bonds.break_force * touching_pull(params.magnet); }
  double bond_torque_limit() const { return params.bonds.break_torque * touching_pull(params.magnet); }

  // Breaks every bond of `cube`; it may bond again after the rebond delay.
  void release(int cube) {
    std::erase_if(bonds, [&](const Bond& b) {
      if (b.connection.a != cube && b.connection.b != cube) return false;
      break_bond(b.connection);
      return true;
    });
  }

  void break_bond(const Connection& c) {
    ++bonds_broken;
    cooldowns.push_back({c.a, c.b, steps + rebond_steps});
  }

  // One implicit friction step for the rigid group whose root cube is `root`: the cubes'
  // wrenches, table contacts and alignment springs gathered about the group's centre of mass,
  // and the resulting rigid velocity given to every cube. Cubes whose share of that motion
  // needs more force or torque than a bond holds are marked overloaded.
  void solve_group_velocity(int root) {
    members.assign(group_members.begin() + group_start[static_cast<std::size_t>(root)],
                   group_members.begin() + group_start[static_cast<std::size_t>(root) + 1]);
    const double m = static_cast<double>(members.size()) * kCubeMass;
    Vec2 center = Vec2::Zero();
    Vec2 momentum = Vec2::Zero();
    for (std::size_t i : members) {
      center += positions[i];
      momentum += kCubeMass * velocities[i].linear;
    }
    center /= static_cast<double>(members.size());
    double inertia = 0.0;
    double angular_momentum = 0.0;
    double spring = 0.0;
    Wrench total;
    group_contacts.clear();
    contact_owner.clear();
    for (std::size_t i : members) {
      const Vec2 r = positions[i] - center;
      inertia += kCubeInertia + kCubeMass * r.squaredNorm();
      angular_momentum += kCubeInertia * velocities[i].angular + kCubeMass * cross(r, velocities[i].linear);
      total.force += wrenches[i].force;
      total.torque += wrenches[i].torque + cross(r, wrenches[i].force);
      spring += alignment_spring(i);
      table_contacts(i, contacts);
      for (const TableContact& c : contacts) {
        group_contacts.push_back({c.offset + r, c.coefficient});
        contact_owner.push_back(i);
      }
    }
    const double h = params.time_step;
    const double drag = params.friction.angular_rate * kCubeInertia;
    const Twist2 u = implicit_velocity_step({momentum / m, angular_momentum / inertia}, {m, inertia}, total,
                                            group_contacts, drag * static_cast<double>(members.size()), spring, h);
    for (std::size_t i : members) new_velocities[i] = {u.linear + u.angular * perp(positions[i] - center), u.angular};
    if (members.size() < 2) return;
    // What the bonds must supply to each cube: its change of momentum minus the forces it
    // feels itself (applied, table friction, drag and the implicit part of its spring).
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::size_t i = members[k];
      Vec2 force = kCubeMass * (new_velocities[i].linear - velocities[i].linear) / h - wrenches[i].force;
      double torque = kCubeInertia * (u.angular - velocities[i].angular) / h - wrenches[i].torque +
                      (drag + h * alignment_spring(i)) * u.angular;
      for (std::size_t c = 0; c < group_contacts.size(); ++c) {
        if (contact_owner[c] != i) continue;
        const Vec2 offset = group_contacts[c].offset - (positions[i] - center);
        const Vec2 friction = -group_contacts[c].coefficient * (new_velocities[i].linear + u.angular * perp(offset));
        force -= friction;
        torque -= cross(offset, friction);
      }
      if (force.norm() > bond_force_limit() || std::abs(torque) > bond_torque_limit()) {
        overloaded.push_back(static_cast<int>(i));
      }
    }
  }

  double alignment_spring(std::size_t i) const {
    return params.alignment.stiffness * magnet_scale[i] * std::max(0.0, cos_to_field(i));
  }

  CubeState cube(std::size_t i) const {
    const double r = cube_radius;
    return {types[i], {positions[i] * r, angles[i]}, Twist2{velocities[i].linear * r, velocities[i].angular}};
  }

  SimParams params;
  double cube_radius;
  Workspace workspace;
  double width;   // r_C
  double height;  // r_C
  FieldState field;
  std::int64_t rebond_steps;
  std::int64_t steps = 0;
  std::vector<CubeType> types;
  std::vector<double> magnet_scale;    // per cube (SimParams::per_cube)
  std::vector<double> friction_scale;
  NeighborGrid grid;

  // The state, in internal units.
  std::vector<BodyState> state;
  std::vector<Bond> bonds;                 // sorted by connection
  std::vector<Cooldown> cooldowns;         // pairs whose bond broke recently

  // Derived from the state after each step.
  std::vector<Vec2> positions;
  std::vector<double> angles;
  std::vector<Twist2> velocities;
  std::vector<Vec2> norths;  // unit direction of each cube's north face
  Vec2 field_north{0.0, 1.0};  // where the field points this step
  std::vector<std::pair<int, int>> pairs;  // cubes within the critical distance
  std::vector<Connection> connections;
  std::vector<Connection> previous;
  std::vector<int> bond_group;             // per cube: rigid group (cubes joined by bonds)
  std::vector<int> group_start;            // group members by root cube, see group_bonded
  std::vector<std::size_t> group_members;
  std::int64_t bonds_broken = 0;
  std::vector<ConnectionEvent> events;
  std::vector<int> structure;  // per cube
  std::vector<int> row;        // per cube, grid y within its structure
  std::vector<int> structure_size, structure_top, structure_bottom, top_count, bottom_count;

  // The Box2D world of the current step (see move_cubes), and what is in it.
  ContactFriction friction_listener;  // outlives the world that points to it
  std::optional<b2World> world;
  std::vector<b2Body*> bodies;  // per cube, null when not in the world; owned by the world
  std::vector<b2Joint*> joints;  // per bond
  std::vector<bool> in_world;
  std::vector<bool> bodies_fast;  // in the world and fast enough to tunnel (kTunnellingStep)

  // Scratch buffers kept to avoid allocating every step.
  std::vector<std::array<Magnet, 4>> magnets;
  std::vector<Wrench> wrenches;
  std::vector<TableContact> contacts, group_contacts;
  std::vector<std::size_t> members, contact_owner;
  std::vector<Twist2> new_velocities;
  std::vector<int> overloaded;
  std::vector<int> adjacency_start, fill, queue;
  std::vector<std::pair<int, int>> adjacency;  // (neighbour, row step)
};

Simulator::Simulator(const Configuration& snapshot, const SimParams& params)
    : impl_(std::make_unique<Impl>(snapshot, params)) {}
Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

const SimParams& Simulator::params() const { return impl_->params; }
double Simulator::cube_radius() const { return impl_->cube_radius; }
const Workspace& Simulator::workspace() const { return impl_->workspace; }
const FieldState& Simulator::field() const { return impl_->field; }
void Simulator::set_field(const FieldState& field) { impl_->field = field; }
void Simulator::step() { impl_->step(); }

void Simulator::advance(double seconds) {
  for (std::int64_t k = whole_periods(seconds, 1.0 / impl_->params.time_step); k > 0; --k) impl_->step();
}

double Simulator::time() const { return impl_->time(); }
std::int64_t Simulator::step_count() const { return impl_->steps; }
std::size_t Simulator::cube_count() const { return impl_->positions.size(); }
CubeState Simulator::cube(std::size_t i) const { return impl_->cube(i); }

Configuration Simulator::snapshot() const {
  Configuration c{impl_->workspace, impl_->cube_radius, impl_->field, {}, {}};
  c.cubes.reserve(cube_count());
  for (std::size_t i = 0; i < cube_count(); ++i) c.cubes.push_back(impl_->cube(i));
  for (const Cooldown& k : impl_->cooldowns) c.bond_cooldowns.push_back({k.a, k.b, k.until - impl_->steps});
  std::sort(c.bond_cooldowns.begin(), c.bond_cooldowns.end(),
            [](const BondCooldown& x, const BondCooldown& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  return c;
}

const std::vector<Connection>& Simulator::connections() const { return impl_->connections; }

std::vector<Structure> Simulator::structures() const { return find_structures(snapshot(), impl_->connections); }

PolyominoMultiset Simulator::shapes() const { return shapes_of(structures()); }

std::vector<ConnectionEvent> Simulator::take_connection_events() { return std::exchange(impl_->events, {}); }

std::int64_t Simulator::bonds_broken() const { return impl_->bonds_broken; }

bool Simulator::is_aligned() const {
  const SettleParams& s = impl_->params.settle;
  for (std::size_t i = 0; i < cube_count(); ++i) {
    if (std::abs(wrap_angle(impl_->field.azimuth - impl_->angles[i])) > s.angle_tolerance) return false;
    if (std::abs(impl_->velocities[i].angular) > s.angular_speed_tolerance) return false;
  }
  return true;
}

}  // namespace mmc::sim

#include "sim/sim_params.hpp"
#include "core/file_format.hpp"

#include <nlohmann/json.hpp>

namespace mmc::sim {

SimParams sim_params_from_json(const JsonReader& in) {
  SimParams p;
  in.expect_keys({}, {"time_step", "velocity_iterations", "position_iterations",
                      "max_angular_speed", "magnet", "alignment", "friction", "bonds", "settle",
                      "connection", "per_cube"});
  read_optional_range(in, "time_step", p.time_step, 1e-4, 0.1, "s");  // shorter never ends a motion
  read_optional_int(in, "velocity_iterations", p.velocity_iterations, 1, 100);
  read_optional_int(in, "position_iterations", p.position_iterations, 1, 100);
  read_optional_range(in, "max_angular_speed", p.max_angular_speed, 1e-3, 100.0, "rad/s");
  if (const auto m = in.find("magnet")) {
    m->expect_keys({}, {"strength", "offset", "critical_distance", "nearest_pairs", "min_separation"});
    // Upper limits keep Box2D finite: far above any real cube, below where forces overflow.
    read_optional_range(*m, "strength", p.magnet.strength, 0.0, 1000.0, "m_cube r_C^5/s^2");
    read_optional_positive(*m, "offset", p.magnet.offset);
    // Cubes that can touch within a step must be among the interacting pairs.
    read_optional_range(*m, "critical_distance", p.magnet.critical_distance, 4.0, 50.0, "r_C");
    read_optional_int(*m, "nearest_pairs", p.magnet.nearest_pairs, 1, 16);
    read_optional_range(*m, "min_separation", p.magnet.min_separation, 0.01, 2.0, "r_C");
    if (p.magnet.offset >= 1.0) m->at("offset").fail("magnets must sit inside the cube (offset < 1)");
  }
  if (const auto a = in.find("alignment")) {
    a->expect_keys({}, {"stiffness"});
    read_optional_range(*a, "stiffness", p.alignment.stiffness, 0.0, 1e6, "m_cube r_C^2/s^2");
  }
  if (const auto f = in.find("friction")) {
    f->expect_keys({}, {"rate", "nominal_fraction", "angular_rate", "cube_cube", "cube_wall"});
    read_optional_range(*f, "rate", p.friction.rate, 0.0, 1000.0, "1/s");
    read_optional_range(*f, "nominal_fraction", p.friction.nominal_fraction, 0.0, 1.0, "");
    read_optional_range(*f, "angular_rate", p.friction.angular_rate, 0.0, 1000.0, "1/s");
    read_optional_range(*f, "cube_cube", p.friction.cube_cube, 0.0, 10.0, "");
    read_optional_range(*f, "cube_wall", p.friction.cube_wall, 0.0, 10.0, "");
  }
  if (const auto b = in.find("bonds")) {
    b->expect_keys({}, {"break_force", "break_torque", "rebond_delay"});
    read_optional_positive(*b, "break_force", p.bonds.break_force);
    read_optional_positive(*b, "break_torque", p.bonds.break_torque);
    read_optional_range(*b, "rebond_delay", p.bonds.rebond_delay, 0.0, 3600.0, "s");
  }
  if (const auto s = in.find("settle")) {
    s->expect_keys({}, {"angle_tolerance", "angular_speed_tolerance", "max_time"});
    read_optional_positive(*s, "angle_tolerance", p.settle.angle_tolerance);
    read_optional_positive(*s, "angular_speed_tolerance", p.settle.angular_speed_tolerance);
    read_optional_range(*s, "max_time", p.settle.max_time, 0.0, 3600.0, "s");
  }
  if (const auto c = in.find("connection")) {
    c->expect_keys({}, {"position", "heading"});
    read_optional_positive(*c, "position", p.connection.position);
    read_optional_positive(*c, "heading", p.connection.heading);
  }
  if (const auto cubes = in.find("per_cube")) {
    for (const JsonReader& c : cubes->elements()) {
      c.expect_keys({}, {"magnet", "friction"});
      CubeVariation v;
      read_optional_range(c, "magnet", v.magnet, 0.1, 10.0, "times the nominal magnet");
      read_optional_range(c, "friction", v.friction, 0.1, 10.0, "times the nominal friction");
      p.per_cube.push_back(v);
    }
  }
  return p;
}

SimParams read_sim_params_file(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kSimParams});
  return sim_params_from_json(JsonReader(doc, path.string()));
}

nlohmann::json to_json(const SimParams& p) {
  nlohmann::json j = {
      {"time_step", p.time_step},
      {"velocity_iterations", p.velocity_iterations},
      {"position_iterations", p.position_iterations},
      {"max_angular_speed", p.max_angular_speed},
      {"magnet",
       {{"strength", p.magnet.strength},
        {"offset", p.magnet.offset},
        {"critical_distance", p.magnet.critical_distance},
        {"nearest_pairs", p.magnet.nearest_pairs},
        {"min_separation", p.magnet.min_separation}}},
      {"alignment", {{"stiffness", p.alignment.stiffness}}},
      {"friction",
       {{"rate", p.friction.rate},
        {"nominal_fraction", p.friction.nominal_fraction},
        {"angular_rate", p.friction.angular_rate},
        {"cube_cube", p.friction.cube_cube},
        {"cube_wall", p.friction.cube_wall}}},
      {"bonds",
       {{"break_force", p.bonds.break_force},
        {"break_torque", p.bonds.break_torque},
        {"rebond_delay", p.bonds.rebond_delay}}},
      {"settle",
       {{"angle_tolerance", p.settle.angle_tolerance},
        {"angular_speed_tolerance", p.settle.angular_speed_tolerance},
        {"max_time", p.settle.max_time}}},
      {"connection", {{"position", p.connection.position}, {"heading", p.connection.heading}}},
  };
  if (!p.per_cube.empty()) {
    nlohmann::json cubes = nlohmann::json::array();
    for (const CubeVariation& v : p.per_cube) cubes.push_back({{"magnet", v.magnet}, {"friction", v.friction}});
    j["per_cube"] = cubes;
  }
  return j;
}

}  // namespace mmc::sim

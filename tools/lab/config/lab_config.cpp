#include "tools/lab/lcm_bridge/message_auth.hpp"
#include "tools/lab/config/lab_config.hpp"

#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/json_io.hpp"
#include "core/error.hpp"
#include "core/file_format.hpp"
#include "core/image_size.hpp"
#include "planner/instance_generators.hpp"
#include "planner/portable_random.hpp"

namespace mmc::lab {
namespace {

std::filesystem::path relative_to(const std::filesystem::path& file, const JsonReader& name) {
  const std::filesystem::path p(name.string());
  return p.is_absolute() ? p : file.parent_path() / p;
}

std::string size_text(int width, int height) { return std::to_string(width) + "×" + std::to_string(height); }

sim::ImagingEffects effects_from_json(const JsonReader& in) {
  in.expect_keys({}, {"blur_sigma_px", "noise_sigma", "illumination_drop", "illumination_direction", "supersampling"});
  sim::ImagingEffects e;
  if (const auto v = in.find("blur_sigma_px")) e.blur_sigma_px = v->non_negative_number();
  if (const auto v = in.find("noise_sigma")) e.noise_sigma = v->non_negative_number();
  if (const auto v = in.find("illumination_drop")) {
    e.illumination_drop = v->non_negative_number();
    if (e.illumination_drop >= 1.0) v->fail("must be below 1 (a fraction of the light)");
  }
  if (const auto v = in.find("illumination_direction")) e.illumination_direction = v->number();
  if (const auto v = in.find("supersampling")) {
    e.supersampling = v->int32();
    if (e.supersampling < 1 || e.supersampling > 16) v->fail("must be 1..16 samples per pixel and axis");
  }
  return e;
}

std::uint64_t seed_from(const JsonReader& in) {
  const std::int64_t seed = in.integer();
  if (seed < 0) in.fail("must be a seed >= 0");
  return static_cast<std::uint64_t>(seed);
}

coil::Vec3 vec3_from(const JsonReader& in, const char* unit) {
  const std::vector<JsonReader> xyz = in.elements();
  if (xyz.size() != 3) in.fail(std::string("expected [x, y, z] in ") + unit);
  return {xyz[0].number(), xyz[1].number(), xyz[2].number()};
}

TrueField true_field_from_json(const JsonReader& in) {
  in.expect_keys({}, {"gain", "cross_coupling", "offset", "azimuth_offset"});
  TrueField f;
  if (const auto v = in.find("gain")) {
    f.gain = vec3_from(*v, "field per nominal field");
    if ((f.gain.array() < 0.5).any() || (f.gain.array() > 2.0).any()) v->fail("each gain must be within 0.5..2");
  }
  if (const auto v = in.find("cross_coupling")) {
    const std::vector<JsonReader> rows = v->elements();
    if (rows.size() != 3) v->fail("expected three rows of three");
    for (int r = 0; r < 3; ++r) f.cross_coupling.row(r) = vec3_from(rows[static_cast<std::size_t>(r)], "field per nominal field").transpose();
    if (f.cross_coupling.cwiseAbs().maxCoeff() > 0.2) v->fail("cross-coupling terms must be within -0.2..0.2");
  }
  if (const auto v = in.find("offset")) {
    f.offset = vec3_from(*v, "tesla");
    if (f.offset.cwiseAbs().maxCoeff() > 1e-3) v->fail("an offset beyond 1 mT is not a coil system's error");
  }
  read_optional_range(in, "azimuth_offset", f.azimuth_offset, -kPi / 4, kPi / 4, "rad");
  return f;
}

CubeScatter scatter_from_json(const JsonReader& in) {
  in.expect_keys({"seed"}, {"magnet", "friction"});
  CubeScatter s;
  s.seed = seed_from(in.at("seed"));
  read_optional_range(in, "magnet", s.magnet, 0.0, 0.5, "(a fraction)");
  read_optional_range(in, "friction", s.friction, 0.0, 0.5, "(a fraction)");
  return s;
}

SimCamera camera_from_json(const JsonReader& in) {
  in.expect_keys({"width", "height", "focal_px", "height_m", "aim", "fps"},
                 {"tilt", "yaw", "jpeg_quality", "effects", "pose_noise", "dropped", "latency", "seed"});
  SimCamera c;
  c.spec.width = in.at("width").int32();
  c.spec.height = in.at("height").int32();
  if (const auto problem = image_size_problem(c.spec.width, c.spec.height)) in.fail("width and height: " + *problem);
  c.spec.focal_px = in.at("focal_px").positive_number();
  c.spec.height_m = in.at("height_m").positive_number();
  const JsonReader aim = in.at("aim");
  const std::vector<JsonReader> xy = aim.elements();
  if (xy.size() != 2) aim.fail("expected [x, y] in metres");
  c.spec.aim = {xy[0].number(), xy[1].number()};
  if (const auto v = in.find("tilt")) c.spec.tilt = v->number();
  if (const auto v = in.find("yaw")) c.spec.yaw = v->number();
  c.fps = in.at("fps").positive_number();
  if (const auto v = in.find("jpeg_quality")) {
    c.jpeg_quality = v->int32();
    if (c.jpeg_quality < 1 || c.jpeg_quality > 100) v->fail("must be 1..100");
  }
  if (const auto e = in.find("effects")) c.effects = effects_from_json(*e);
  read_optional_range(in, "pose_noise", c.errors.pose_noise, 0.0, 0.01, "m");
  read_optional_range(in, "dropped", c.errors.dropped, 0.0, 0.9, "(a probability)");
  read_optional_range(in, "latency", c.errors.latency, 0.0, 5.0, "s");
  if (const auto v = in.find("seed")) c.errors.seed = seed_from(*v);
  return c;
}

// The start must hold the lab's cubes in the lab's workspace, in tag-table order.
void check_start(const Configuration& start, const JsonReader& where, const LabConfig& lab) {
  const std::vector<CubeType> types = lab.cube_types();
  const std::string vision = lab.vision_file.string();
  if (start.cubes.size() != types.size()) {
    where.fail("the start has " + std::to_string(start.cubes.size()) + " cubes, the tag table of " + vision + " " +
               std::to_string(types.size()));
  }
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (start.cubes[i].type != types[i]) {
      where.fail("cube " + std::to_string(i) + " of the start is " + std::string(to_string(start.cubes[i].type)) +
                 ", row " + std::to_string(i) + " of the tag table of " + vision + " is " +
                 std::string(to_string(types[i])));
    }
  }
  if (start.workspace != lab.workspace() || start.cube_radius != lab.cube_radius()) {
    where.fail("the start's workspace and cube radius differ from those of " + vision);
  }
}

InitialCubes initial_from_json(const JsonReader& in, const LabConfig& lab) {
  if (in.has("configuration")) {
    in.expect_keys({"configuration"});
    const Configuration start = read_configuration_file(relative_to(lab.file, in.at("configuration")));
    check_start(start, in.at("configuration"), lab);
    return start;
  }
  in.expect_keys({"random_seed"}, {"allow_contacts"});
  RandomStart r{seed_from(in.at("random_seed")), false};
  if (const auto v = in.find("allow_contacts")) r.allow_contacts = v->boolean();
  return r;
}

sim::SimParams sim_params_from(const JsonReader& in, const std::filesystem::path& file);

SimTable sim_table_from_json(const JsonReader& in, const LabConfig& lab) {
  in.expect_keys({"kind", "initial", "camera"},
                 {"input", "truth_rate", "min_field", "disturbance", "hand", "physics", "scatter", "field"});
  SimTable t;
  if (const auto v = in.find("input")) {
    const std::string input = v->string();
    if (input == "coil_cmd") t.input = SimInput::kCoilCommands;
    else if (input == "field_cmd") t.input = SimInput::kFieldCommands;
    else v->fail("unknown input \"" + input + "\" (expected \"coil_cmd\" or \"field_cmd\")");
  }
  if (t.input == SimInput::kCoilCommands && !lab.coils) {
    in.fail("a table moved by coil set-points needs \"coils\" (or \"input\": \"field_cmd\")");
  }
  if (!std::holds_alternative<vision::LcmFrameSpec>(lab.vision.source)) {
    in.fail("a simulated table publishes its camera frames over LCM: the \"source\" of " + lab.vision_file.string() +
            " must be {\"lcm\": \"MMC_CAMERA\"}");
  }
  t.initial = initial_from_json(in.at("initial"), lab);
  if (const auto v = in.find("truth_rate")) t.truth_rate = v->positive_number();
  if (const auto v = in.find("min_field")) t.min_field = v->positive_number();
  const JsonReader camera = in.at("camera");
  t.camera = camera_from_json(camera);
  const vision::CalibrationRecord& calibration = lab.vision.pipeline.calibration;
  if (t.camera.spec.width != calibration.image_width || t.camera.spec.height != calibration.image_height) {
    camera.fail(size_text(t.camera.spec.width, t.camera.spec.height) + " pixels, but the calibration of " +
                lab.vision_file.string() + " is for " + size_text(calibration.image_width, calibration.image_height) +
                " frames");
  }
  if (const auto d = in.find("disturbance")) {
    d->expect_keys({"separate_first_join"});
    t.separate_first_join = d->at("separate_first_join").positive_number();
  }
  if (const auto h = in.find("hand")) {
    h->expect_keys({"delay"});
    t.hand_delay = 0.0;
    read_optional_range(*h, "delay", *t.hand_delay, 0.0, 3600.0, "s");
  }
  if (const auto v = in.find("physics")) {
    t.physics = sim_params_from(*v, lab.file);
    if (!t.physics->per_cube.empty()) v->fail("the table's cubes scatter through \"scatter\", not per_cube");
  }
  if (const auto v = in.find("scatter")) t.scatter = scatter_from_json(*v);
  if (const auto v = in.find("field")) {
    t.field = true_field_from_json(*v);
    if (t.input != SimInput::kCoilCommands && (t.field.gain != coil::Vec3::Ones() || !t.field.cross_coupling.isZero() ||
                                               !t.field.offset.isZero())) {
      v->fail("gain, cross_coupling and offset act on coil currents: they need \"input\": \"coil_cmd\"");
    }
  }
  return t;
}

PlannerSettings planner_from_json(const JsonReader& in) {
  in.expect_keys({}, {"strategy", "timeout", "jobs", "improve", "local"});
  PlannerSettings p;
  if (const auto v = in.find("strategy")) {
    const auto strategy = planner::parse_strategy(v->string());
    if (!strategy) v->fail("unknown strategy (expected \"min-dist\", \"grow-largest\" or \"grow-smallest\")");
    p.strategy = *strategy;
  }
  read_optional_range(in, "timeout", p.timeout_s, 0.1, 86400.0, "s");
  read_optional_int(in, "jobs", p.jobs, 1, 256);
  read_optional_int(in, "improve", p.effort.improve_local_plans, 0, 1000000);
  if (const auto v = in.find("local")) p.local = planner::local_planner_options_from_json(*v);
  return p;
}

int count_at_least(const JsonReader& in, int least) {
  const int n = in.int32();
  if (n < least) in.fail("must be at least " + std::to_string(least));
  return n;
}

ExecutorSettings executor_from_json(const JsonReader& in) {
  in.expect_keys({}, {"command_rate", "field_magnitude", "max_angular_speed", "max_replans", "stable_states",
                      "stable_distance", "state_timeout", "drift", "max_local_replans", "check_every",
                      "separation_wait"});
  ExecutorSettings e;
  if (const auto v = in.find("command_rate")) e.command_rate = v->positive_number();
  if (const auto v = in.find("field_magnitude")) e.field_magnitude = v->positive_number();
  if (const auto v = in.find("max_angular_speed")) e.max_angular_speed = v->positive_number();
  if (const auto v = in.find("max_replans")) e.max_replans = count_at_least(*v, 0);
  if (const auto v = in.find("stable_states")) e.stable_states = count_at_least(*v, 1);
  if (const auto v = in.find("stable_distance")) e.stable_distance = v->positive_number();
  if (const auto v = in.find("state_timeout")) e.state_timeout = v->positive_number();
  read_optional_range(in, "drift", e.drift, 0.02, 10.0, "r_C");
  if (const auto v = in.find("max_local_replans")) e.max_local_replans = count_at_least(*v, 0);
  read_optional_range(in, "check_every", e.check_every, 0.5, 3600.0, "s");
  read_optional_range(in, "separation_wait", e.separation_wait, 0.0, 86400.0, "s");
  return e;
}

Supervision supervision_from_json(const JsonReader& in) {
  in.expect_keys({}, {"max_restarts", "stop_timeout"});
  Supervision s;
  if (const auto v = in.find("max_restarts")) s.max_restarts = count_at_least(*v, 0);
  if (const auto v = in.find("stop_timeout")) s.stop_timeout = v->positive_number();
  return s;
}

// Inline parameters or a file; the angular speed limit is the executor's, never the file's.
sim::SimParams sim_params_from(const JsonReader& in, const std::filesystem::path& file) {
  if (!in.json().is_string()) {
    if (in.has("max_angular_speed")) in.fail("set the lab's angular speed limit in executor.max_angular_speed");
    return sim::sim_params_from_json(in);
  }
  const std::filesystem::path path = relative_to(file, in);
  const nlohmann::json doc = read_json_document(path, {formats::kSimParams});
  return sim_params_from(JsonReader(doc, path.string()), file);
}

}  // namespace

std::vector<CubeType> LabConfig::cube_types() const {
  std::vector<CubeType> types;
  for (const vision::CubeTag& c : vision.pipeline.tags.cubes) types.push_back(c.type);
  return types;
}

LabConfig read_lab_config(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kLab});
  const JsonReader in(doc, path.string());
  in.expect_keys({"lcm_url", "vision", "table"},
                 {"coils", "auth_key", "time_scale", "sim_params", "planner", "executor", "supervision"});
  LabConfig lab;
  lab.file = path;
  lab.lcm_url = in.at("lcm_url").string();
  if (lab.lcm_url.empty()) in.at("lcm_url").fail("must name an LCM provider, e.g. \"udpm://239.255.76.67:7667?ttl=0\"");
  lab.vision_file = relative_to(path, in.at("vision"));
  lab.vision = vision::read_vision_config(lab.vision_file);
  if (lab.vision.pipeline.tags.cubes.empty()) in.at("vision").fail("the tag table of the lab has no cubes");
  if (const auto k = in.find("auth_key")) {
    lab.auth_key_file = relative_to(path, *k);
    lcm_bridge::AuthKey::read(*lab.auth_key_file);  // its errors belong to the lab file's reading
  }
  if (const auto c = in.find("coils")) {
    lab.coils_file = relative_to(path, *c);
    lab.coils = coil::read_coil_driver_config(*lab.coils_file);
  }
  if (const auto v = in.find("time_scale")) lab.time_scale = v->positive_number();
  if (const auto v = in.find("sim_params")) lab.sim_params = sim_params_from(*v, path);
  if (const auto v = in.find("planner")) lab.planner = planner_from_json(*v);
  if (const auto v = in.find("executor")) lab.executor = executor_from_json(*v);
  if (const auto v = in.find("supervision")) lab.supervision = supervision_from_json(*v);
  lab.sim_params.max_angular_speed = lab.executor.max_angular_speed;
  if (lab.coils && lab.executor.field_magnitude > lab.coils->controller.command.max_magnitude) {
    const auto executor = in.find("executor");
    const JsonReader where = executor && executor->has("field_magnitude") ? executor->at("field_magnitude") : in;
    where.fail("the field magnitude " + std::to_string(lab.executor.field_magnitude) + " T is above the max_field of " +
               lab.coils_file->string());
  }

  const JsonReader table = in.at("table");
  const std::string kind = table.at("kind").string();
  if (kind == "sim") {
    lab.sim = sim_table_from_json(table, lab);
    if (lab.sim->min_field >= lab.executor.field_magnitude) {
      table.fail("\"min_field\" must be below the executor's field_magnitude, or the cubes never move");
    }
    // A time-scaled table gets every command time_scale times faster: the field must still
    // change at least once per simulator step, or the table walks another path than the plan.
    const double step = lab.sim_params.time_step;
    const auto too_coarse = [&](double period_lab, const std::string& what) {
      if (period_lab <= step * (1.0 + 1e-9)) return;
      (in.find("time_scale") ? in.at("time_scale") : in)
          .fail(fmt::format("at time_scale {:g} the {} reaches the simulated table every {:.1f} ms of lab time, coarser "
                            "than the planner's step of {:.1f} ms: lower time_scale or shorten the period",
                            lab.time_scale, what, 1e3 * period_lab, 1e3 * step));
    };
    too_coarse(lab.time_scale / lab.executor.command_rate, "executor's command_rate");
    if (lab.coils && lab.sim->input == SimInput::kCoilCommands) {
      too_coarse(lab.time_scale * lab.coils->tick_period, "coil driver's tick_period");
    }
  } else if (kind == "real") {
    table.expect_keys({"kind"});
    if (lab.time_scale != 1.0) in.at("time_scale").fail("a real table runs in real time: time_scale must be 1");
  } else {
    table.at("kind").fail("unknown table \"" + kind + "\" (expected \"sim\" or \"real\")");
  }
  return lab;
}

sim::SimParams table_physics(const LabConfig& lab) {
  if (!lab.sim) throw UserError(lab.file.string() + ": a real table has no simulated physics");
  sim::SimParams p = lab.sim->physics.value_or(lab.sim_params);
  p.max_angular_speed = lab.executor.max_angular_speed;
  const CubeScatter& s = lab.sim->scatter;
  if (s.magnet > 0.0 || s.friction > 0.0) {
    std::mt19937_64 rng(s.seed);
    for (std::size_t i = 0; i < lab.cube_types().size(); ++i) {
      const double magnet = 1.0 + s.magnet * planner::uniform_real(rng, -1.0, 1.0);
      const double friction = 1.0 + s.friction * planner::uniform_real(rng, -1.0, 1.0);
      p.per_cube.push_back({magnet, friction});
    }
  }
  return p;
}

coil::FieldModel true_field_model(const LabConfig& lab) {
  if (!lab.sim || !lab.coils) throw UserError(lab.file.string() + ": the true field needs a simulated table and coils");
  const TrueField& f = lab.sim->field;
  const coil::FieldModel& nominal = lab.coils->model;
  const coil::Mat3 m = (coil::Mat3::Identity() + f.cross_coupling) * nominal.actuation() * f.gain.asDiagonal();
  return coil::FieldModel(m, nominal.offset() + f.offset);
}

Configuration initial_configuration(const LabConfig& lab, std::optional<std::uint64_t> seed) {
  if (!lab.sim) throw UserError(lab.file.string() + ": a real table has no simulated start");
  if (const auto* start = std::get_if<Configuration>(&lab.sim->initial)) {
    if (seed) throw UserError(lab.file.string() + ": /table/initial: a seed needs a random start (\"random_seed\")");
    return *start;
  }
  const RandomStart& random = std::get<RandomStart>(lab.sim->initial);
  // A column of the lab's cubes: its cells keep the tag-table order, and so do the cubes.
  std::vector<Cell> cells;
  const std::vector<CubeType> types = lab.cube_types();
  for (std::size_t i = 0; i < types.size(); ++i) cells.push_back({{0, static_cast<int>(i)}, types[i]});
  planner::RandomConfigurationOptions options;
  options.workspace = lab.workspace();
  options.cube_radius = lab.cube_radius();
  options.allow_contacts = random.allow_contacts;
  return planner::random_configuration(Polyomino(std::move(cells)), options, seed.value_or(random.seed));
}

}  // namespace mmc::lab

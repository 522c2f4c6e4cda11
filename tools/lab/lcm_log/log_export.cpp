#include "tools/lab/lcm_log/log_export.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <mmc/camera_frame_t.hpp>
#include <mmc/coil_cmd_t.hpp>
#include <mmc/coil_reset_t.hpp>
#include <mmc/coil_status_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/goal_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/lab_clock_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/separation_request_t.hpp>
#include <mmc/sim_truth_t.hpp>
#include <mmc/tag_detections_t.hpp>
#include <mmc/workspace_state_t.hpp>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace mmc::lcm_log {
namespace {

using Value = std::variant<std::monostate, std::int64_t, double, bool, std::string>;
using Row = std::vector<Value>;

/// What one message exports: its type's columns (the same for every message of the type) and
/// its rows.
struct Exported {
  std::string type;
  const std::vector<std::string>* columns = nullptr;
  std::vector<Row> rows;
};

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Row joined(Row a, const Row& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The message's own row repeated before each element's, or once with empty element columns.
template <typename Element, typename ElementRow>
std::vector<Row> per_element(const Row& head, const std::vector<Element>& elements, std::size_t element_columns,
                             ElementRow element_row) {
  std::vector<Row> rows;
  for (std::size_t k = 0; k < elements.size(); ++k) rows.push_back(joined(head, element_row(elements[k], k)));
  if (rows.empty()) rows.push_back(joined(head, Row(element_columns)));
  return rows;
}

// A message authentication code that is not all zeros: the message was signed.
template <typename Bytes>
bool any_byte(const Bytes& mac) {
  return std::any_of(std::begin(mac), std::end(mac), [](auto b) { return b != 0; });
}

Row xyz(const double (&v)[3]) { return {v[0], v[1], v[2]}; }
std::vector<std::string> xyz_columns(const std::string& name, const std::string& unit) {
  return {name + "_x_" + unit, name + "_y_" + unit, name + "_z_" + unit};
}

Exported export_message(const field_cmd_t& m) {
  static const std::vector<std::string> columns = {"utime_us", "seq", "azimuth_rad", "elevation", "elevation_angle_rad",
                                                   "magnitude_T", "lab_time_s", "signed"};
  return {"field_cmd_t", &columns,
          {{m.utime, m.seq, m.azimuth, std::int64_t{m.elevation}, m.elevation_angle, m.magnitude, m.lab_time,
            any_byte(m.mac)}}};
}

Exported export_message(const coil_cmd_t& m) {
  static const std::vector<std::string> columns =
      joined(joined({"utime_us", "seq", "field_cmd_seq", "field_cmd_lab_time_s"}, xyz_columns("current", "A")),
             joined(xyz_columns("field", "T"), {"saturated", "scale"}));
  return {"coil_cmd_t", &columns,
          {joined(joined(Row{m.utime, m.seq, m.field_cmd_seq, m.field_cmd_lab_time}, xyz(m.current)),
                  joined(xyz(m.field), Row{m.saturated != 0, m.scale}))}};
}

Exported export_message(const coil_status_t& m) {
  static const std::vector<std::string> columns = joined(
      joined(joined({"utime_us", "seq", "backend", "link_ok"}, xyz_columns("current", "A")),
             joined(xyz_columns("temperature", "degC"), {"faults", "last_seq_seen"})),
      joined(joined(xyz_columns("setpoint", "A"), xyz_columns("temperature_estimate", "degC")),
             {"device_faults", "commands_rejected", "message"}));
  return {"coil_status_t", &columns,
          {joined(joined(joined(Row{m.utime, m.seq, m.backend, m.link_ok != 0}, xyz(m.current)),
                         joined(xyz(m.temperature), Row{std::int64_t{m.faults}, m.last_seq_seen})),
                  joined(joined(xyz(m.setpoint), xyz(m.temperature_estimate)),
                         Row{std::int64_t{m.device_faults}, m.commands_rejected, m.message}))}};
}

const std::vector<std::string>& cube_columns() {
  static const std::vector<std::string> columns = {"cube_id", "cube_type", "x_m", "y_m", "theta_rad", "vx_m_s",
                                                   "vy_m_s", "omega_rad_s", "age_frames", "misses", "quality"};
  return columns;
}

Row cube_row(const cube_state_t& c, std::size_t) {
  return {std::int64_t{c.id}, std::int64_t{c.type}, c.x, c.y, c.theta, c.vx, c.vy, c.omega, std::int64_t{c.age},
          std::int64_t{c.misses}, c.quality};
}

const std::vector<std::string>& state_columns() {
  static const std::vector<std::string> columns = {"utime_us",  "seq",        "width_m",           "height_m",
                                                   "cube_radius_m", "field_azimuth_rad", "elevation", "structures"};
  return columns;
}

Row state_row(const workspace_state_t& s) {
  return {s.utime, s.seq, s.width, s.height, s.cube_radius, s.field_azimuth, std::int64_t{s.elevation},
          std::int64_t{s.num_structures}};
}

Exported export_message(const workspace_state_t& m) {
  static const std::vector<std::string> columns = joined(state_columns(), cube_columns());
  return {"workspace_state_t", &columns, per_element(state_row(m), m.cubes, cube_columns().size(), cube_row)};
}

Exported export_message(const sim_truth_t& m) {
  static const std::vector<std::string> columns =
      joined(joined({"truth_utime_us", "truth_seq", "sim_time_s"}, state_columns()), cube_columns());
  return {"sim_truth_t", &columns,
          per_element(joined(Row{m.utime, m.seq, m.sim_time}, state_row(m.state)), m.state.cubes,
                      cube_columns().size(), cube_row)};
}

Exported export_message(const heartbeat_t& m) {
  static const std::vector<std::string> columns = {"utime_us", "seq", "node", "pid", "status", "message"};
  return {"heartbeat_t", &columns,
          {{m.utime, m.seq, m.node, std::int64_t{m.pid}, std::int64_t{m.status}, m.message}}};
}

Exported export_message(const lab_clock_t& m) {
  static const std::vector<std::string> columns = {"utime_us", "seq", "lab_time_s", "time_scale"};
  return {"lab_clock_t", &columns, {{m.utime, m.seq, m.lab_time, m.time_scale}}};
}

Exported export_message(const tag_detections_t& m) {
  static const std::vector<std::string> detection_columns = {
      "tag_id", "hamming", "decision_margin", "center_x_px", "center_y_px", "corner0_x_px", "corner0_y_px",
      "corner1_x_px", "corner1_y_px", "corner2_x_px", "corner2_y_px", "corner3_x_px", "corner3_y_px"};
  static const std::vector<std::string> columns =
      joined({"utime_us", "seq", "frame_utime_us", "frame_seq", "family", "detect_ms"}, detection_columns);
  const auto detection_row = [](const tag_detection_t& d, std::size_t) {
    Row r = {std::int64_t{d.id}, std::int64_t{d.hamming}, d.decision_margin, d.center[0], d.center[1]};
    for (const auto& corner : d.corners) r.insert(r.end(), {corner[0], corner[1]});
    return r;
  };
  return {"tag_detections_t", &columns,
          per_element(Row{m.utime, m.seq, m.frame_utime, m.frame_seq, m.family, m.detect_ms}, m.detections,
                      detection_columns.size(), detection_row)};
}

Exported export_message(const plan_t& m) {
  static const std::vector<std::string> motion_columns = {"motion_index", "kind", "angle_rad", "cycles", "seconds",
                                                          "motion_elevation"};
  static const std::vector<std::string> columns =
      joined({"utime_us", "seq", "goal_seq", "state_seq", "success", "failure", "cost_rad", "planning_time_s",
              "n_local", "n_config"},
             motion_columns);
  const auto motion_row = [](const motion_t& k, std::size_t index) {
    return Row{static_cast<std::int64_t>(index), std::int64_t{k.kind}, k.angle, std::int64_t{k.cycles}, k.seconds,
               std::int64_t{k.elevation}};
  };
  return {"plan_t", &columns,
          per_element(Row{m.utime, m.seq, m.goal_seq, m.state_seq, m.success != 0, m.failure, m.cost, m.planning_time_s,
                          std::int64_t{m.n_local}, std::int64_t{m.n_config}},
                      m.motions, motion_columns.size(), motion_row)};
}

Exported export_message(const goal_t& m) {
  static const std::vector<std::string> cell_columns = {"cell_x", "cell_y", "cell_type"};
  static const std::vector<std::string> columns =
      joined({"utime_us", "seq", "name", "strategy", "timeout_s", "signed"}, cell_columns);
  const auto cell_row = [](const grid_cell_t& c, std::size_t) {
    return Row{std::int64_t{c.x}, std::int64_t{c.y}, std::int64_t{c.type}};
  };
  return {"goal_t", &columns,
          per_element(Row{m.utime, m.seq, m.name, m.strategy, m.timeout_s, any_byte(m.mac)}, m.cells,
                      cell_columns.size(), cell_row)};
}

Exported export_message(const separation_request_t& m) {
  static const std::vector<std::string> columns = {"utime_us", "seq", "goal", "whole", "signed", "cube"};
  const auto cube = [](std::int32_t c, std::size_t) { return Row{std::int64_t{c}}; };
  return {"separation_request_t", &columns,
          per_element(Row{m.utime, m.seq, m.goal, m.whole != 0, any_byte(m.mac)}, m.cubes, 1, cube)};
}

Exported export_message(const coil_reset_t& m) {
  static const std::vector<std::string> columns = {"utime_us", "seq", "requested_by", "signed"};
  return {"coil_reset_t", &columns, {{m.utime, m.seq, m.requested_by, any_byte(m.mac)}}};
}

Exported export_message(const camera_frame_t& m) {
  static const std::vector<std::string> columns = {"utime_us", "seq",          "camera",   "width_px", "height_px",
                                                   "stride",   "pixel_format", "encoding", "size_bytes"};
  return {"camera_frame_t", &columns,
          {{m.utime, m.seq, m.camera, std::int64_t{m.width}, std::int64_t{m.height}, std::int64_t{m.stride},
            std::int64_t{m.pixel_format}, std::int64_t{m.encoding}, std::int64_t{m.size}}}};
}

// The fingerprint an encoded message starts with (big-endian).
std::optional<std::int64_t> fingerprint(const std::vector<std::uint8_t>& data) {
  if (data.size() < 8) return std::nullopt;
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v = (v << 8) | data[static_cast<std::size_t>(k)];
  return static_cast<std::int64_t>(v);
}

using Exporter = std::function<std::optional<Exported>(const std::vector<std::uint8_t>&)>;

template <typename Message>
std::pair<std::int64_t, Exporter> exporter() {
  return {Message::getHash(), [](const std::vector<std::uint8_t>& data) -> std::optional<Exported> {
            Message m{};
            if (m.decode(data.data(), 0, static_cast<int>(data.size())) < 0) return std::nullopt;
            return export_message(m);
          }};
}

const std::map<std::int64_t, Exporter>& exporters() {
  static const std::map<std::int64_t, Exporter> table = {
      exporter<field_cmd_t>(),        exporter<coil_cmd_t>(),     exporter<coil_status_t>(),
      exporter<workspace_state_t>(),  exporter<sim_truth_t>(),    exporter<heartbeat_t>(),
      exporter<lab_clock_t>(),        exporter<tag_detections_t>(), exporter<plan_t>(),
      exporter<goal_t>(),             exporter<separation_request_t>(), exporter<coil_reset_t>(),
      exporter<camera_frame_t>()};
  return table;
}

std::string csv_field(const Value& v) {
  struct {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(std::int64_t i) const { return fmt::format("{}", i); }
    std::string operator()(double d) const { return fmt::format("{}", d); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const {
      if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
      std::string quoted = "\"";
      for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
      return quoted + "\"";
    }
  } visitor;
  return std::visit(visitor, v);
}

nlohmann::ordered_json json_value(const Value& v) {
  struct {
    nlohmann::ordered_json operator()(std::monostate) const { return nullptr; }
    nlohmann::ordered_json operator()(std::int64_t i) const { return i; }
    nlohmann::ordered_json operator()(double d) const { return d; }  // NaN and infinities become null
    nlohmann::ordered_json operator()(bool b) const { return b; }
    nlohmann::ordered_json operator()(const std::string& s) const { return s; }
  } visitor;
  return std::visit(visitor, v);
}

// One table file: the header on opening (CSV), then rows.
class TableFile {
 public:
  TableFile(const std::filesystem::path& path, ExportFormat format, const std::vector<std::string>& columns)
      : path_(path), format_(format), columns_(columns), out_(path, std::ios::trunc) {
    if (!out_) throw UserError(path.string() + ": cannot write the table");
    if (format_ == ExportFormat::kCsv) {
      out_ << "log_utime_us";
      for (const std::string& c : columns) out_ << "," << c;
      out_ << "\n";
    }
  }

  void write(std::int64_t log_utime, const Row& row) {
    if (format_ == ExportFormat::kCsv) {
      out_ << log_utime;
      for (const Value& v : row) out_ << "," << csv_field(v);
      out_ << "\n";
    } else {
      nlohmann::ordered_json line = {{"log_utime_us", log_utime}};
      for (std::size_t k = 0; k < row.size(); ++k) line[columns_[k]] = json_value(row[k]);
      out_ << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";  // strings off the bus need not be UTF-8
    }
    if (!out_) throw UserError(path_.string() + ": cannot write the table (disk full?)");
  }

 private:
  std::filesystem::path path_;
  ExportFormat format_;
  const std::vector<std::string>& columns_;
  std::ofstream out_;
};

std::string file_stem(const std::string& channel) {
  std::string s = channel;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  }
  return s.empty() ? "_" : s;
}

}  // namespace

ExportSummary export_log(const std::filesystem::path& log, const ExportOptions& options) {
  EventLogReader reader(log);
  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error) throw UserError(options.out_dir.string() + ": cannot make the folder: " + error.message());
  const std::string ext = options.format == ExportFormat::kCsv ? ".csv" : ".jsonl";
  ExportSummary summary;
  // By channel and type: a channel that carries two types gets a file for each.
  std::map<std::pair<std::string, std::string>, std::unique_ptr<TableFile>> files;
  std::map<std::pair<std::string, std::string>, std::string> names;
  std::map<std::string, std::string> first_type;  // of each channel
  while (const std::optional<LogEvent> event = reader.next()) {
    if (!options.channels.accepts(event->channel)) continue;
    const std::optional<std::int64_t> hash = fingerprint(event->data);
    const auto found = hash ? exporters().find(*hash) : exporters().end();
    if (found == exporters().end()) {
      ++summary.unknown[event->channel];
      continue;
    }
    const std::optional<Exported> exported = found->second(event->data);
    if (!exported) {
      ++summary.undecodable;
      continue;
    }
    const auto key = std::make_pair(event->channel, exported->type);
    auto file = files.find(key);
    if (file == files.end()) {
      const auto [first, inserted] = first_type.emplace(event->channel, exported->type);
      const std::string name = file_stem(event->channel) + (first->second == exported->type ? "" : "." + exported->type) + ext;
      names[key] = name;
      file = files.emplace(key, std::make_unique<TableFile>(options.out_dir / name, options.format, *exported->columns))
                 .first;
    }
    for (const Row& row : exported->rows) file->second->write(event->timestamp, row);
    summary.rows[names[key]] += static_cast<std::int64_t>(exported->rows.size());
    ++summary.messages;
  }
  return summary;
}

}  // namespace mmc::lcm_log

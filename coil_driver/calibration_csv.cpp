// Reading calibration samples from CSV (declared in calibration_fit.hpp).

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "coil_driver/calibration_fit.hpp"
#include "coil_driver/channels.hpp"
#include "core/error.hpp"

namespace mmc::coil {
namespace {

constexpr std::array<std::string_view, 6> kColumns = {"ix", "iy", "iz", "bx", "by", "bz"};
// A sample beyond what any coil may carry, or a field ten times the largest a configuration may
// command, is a typo or a unit slip (mT for T), not a measurement.
constexpr std::array<double, 6> kMaxMagnitude = {kMaxCoilCurrent,         kMaxCoilCurrent,         kMaxCoilCurrent,
                                                 10 * kMaxCommandedField, 10 * kMaxCommandedField, 10 * kMaxCommandedField};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  for (;;) {
    const auto comma = line.find(',');
    cells.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return cells;
    line.remove_prefix(comma + 1);
  }
}

}  // namespace

std::vector<CalibrationSample> read_calibration_csv(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) throw UserError(path.string() + ": a directory, not a samples file");
  std::ifstream in(path);
  if (!in) throw UserError(path.string() + ": cannot open the samples file");
  const auto fail = [&](int line, const std::string& what) -> UserError {
    return UserError(path.string() + ":" + std::to_string(line) + ": " + what);
  };
  std::array<std::size_t, 6> column_of{};  // kColumns[j] is cell column_of[j]
  bool have_header = false;
  std::vector<CalibrationSample> samples;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    const std::string_view content = trim(text);
    if (content.empty() || content.front() == '#') continue;
    const std::vector<std::string_view> cells = split(content);
    if (!have_header) {
      std::map<std::string_view, std::size_t> index;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (!index.emplace(cells[c], c).second) throw fail(line, "column \"" + std::string(cells[c]) + "\" appears twice");
      }
      for (std::size_t j = 0; j < kColumns.size(); ++j) {
        const auto it = index.find(kColumns[j]);
        if (it == index.end()) {
          throw fail(line, "the header lacks column \"" + std::string(kColumns[j]) +
                               "\" (expected ix,iy,iz,bx,by,bz: amperes and tesla)");
        }
        column_of[j] = it->second;
      }
      if (cells.size() != kColumns.size()) throw fail(line, "the header has columns beyond ix,iy,iz,bx,by,bz");
      have_header = true;
      continue;
    }
    if (cells.size() != kColumns.size()) {
      throw fail(line, "expected 6 values, found " + std::to_string(cells.size()));
    }
    std::array<double, 6> v{};
    for (std::size_t j = 0; j < kColumns.size(); ++j) {
      const std::string_view cell = cells[column_of[j]];
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v[j]);
      if (ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(v[j])) {
        throw fail(line, "column " + std::string(kColumns[j]) + ": \"" + std::string(cell) + "\" is not a finite number");
      }
      if (std::abs(v[j]) > kMaxMagnitude[j]) {
        throw fail(line, fmt::format("column {}: {} is beyond ±{} {}", kColumns[j], cell, kMaxMagnitude[j],
                                     j < 3 ? "A (the most a coil may carry)" : "T (check the unit: tesla)"));
      }
    }
    samples.push_back({Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])});
  }
  if (!have_header) throw UserError(path.string() + ": empty: no header ix,iy,iz,bx,by,bz");
  return samples;
}

}  // namespace mmc::coil

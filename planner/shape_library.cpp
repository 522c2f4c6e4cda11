#include "planner/shape_library.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string>

#include "core/error.hpp"

namespace mmc::planner {
namespace {

struct Drawing {
  std::string_view name;
  std::vector<std::string_view> rows;  // north first; 'X' a cube, '.' empty
};

// 11 to 13 cubes each.
const std::vector<Drawing>& letter_drawings() {
  static const std::vector<Drawing> kDrawings = {
      {"C", {"XXXX", "X...", "X...", "X...", "XXXX"}},
      {"S", {"XXX", "X..", "XXX", "..X", "XXX"}},
      {"A", {"XXX", "X.X", "XXX", "X.X", "X.X"}},
      {"O", {"XXXX", "X..X", "X..X", "XXXX"}},
      {"I", {"XXXXX", "..X..", "..X..", "XXXXX"}},
      {"H", {"X..X", "X..X", "XXXX", "X..X", "X..X"}},
      {"plus", {"...X...", "...X...", "...X...", "XXXXXXX", "...X...", "...X...", "...X..."}},
  };
  return kDrawings;
}

constexpr std::string_view kRectangles[] = {"3x3", "5x2", "2x5", "10x1", "1x10"};
constexpr int kMaxRectangleSide = 100;

CubeType colour_of(GridPos pos, Colouring colouring) {
  const int parity = colouring == Colouring::kCheckerboard ? pos.x + pos.y : pos.x;
  return parity % 2 == 0 ? CubeType::kRed : CubeType::kBlue;
}

Polyomino draw(const std::vector<std::string_view>& rows, Colouring colouring) {
  std::vector<Cell> cells;
  const int height = static_cast<int>(rows.size());
  for (int r = 0; r < height; ++r) {
    const std::string_view row = rows[static_cast<std::size_t>(r)];
    for (int x = 0; x < static_cast<int>(row.size()); ++x) {
      if (row[static_cast<std::size_t>(x)] != 'X') continue;
      const GridPos pos{x, height - 1 - r};
      cells.push_back({pos, colour_of(pos, colouring)});
    }
  }
  return Polyomino(std::move(cells));
}

std::optional<int> parse_side(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 1 ||
      value > kMaxRectangleSide) {
    return std::nullopt;
  }
  return value;
}

// "HxW" with both sides in 1..kMaxRectangleSide.
std::optional<Polyomino> rectangle(std::string_view name, Colouring colouring) {
  const auto x = name.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  const auto height = parse_side(name.substr(0, x));
  const auto width = parse_side(name.substr(x + 1));
  if (!height || !width) return std::nullopt;
  std::vector<Cell> cells;
  for (int cx = 0; cx < *width; ++cx) {
    for (int cy = 0; cy < *height; ++cy) cells.push_back({{cx, cy}, colour_of({cx, cy}, colouring)});
  }
  return Polyomino(std::move(cells));
}

bool same_letters(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char p, char q) {
    return std::tolower(static_cast<unsigned char>(p)) == std::tolower(static_cast<unsigned char>(q));
  });
}

}  // namespace

std::string_view to_string(Colouring colouring) {
  return colouring == Colouring::kCheckerboard ? "checkerboard" : "columns";
}

std::optional<Colouring> parse_colouring(std::string_view text) {
  if (text == "checkerboard") return Colouring::kCheckerboard;
  if (text == "columns") return Colouring::kColumns;
  return std::nullopt;
}

Target named_shape(std::string_view name, Colouring colouring) {
  const std::string label = std::string(name) + " " + std::string(to_string(colouring));
  if (auto shape = rectangle(name, colouring)) return {std::move(*shape), label};
  for (const Drawing& d : letter_drawings()) {
    if (same_letters(d.name, name)) {
      return {draw(d.rows, colouring), std::string(d.name) + " " + std::string(to_string(colouring))};
    }
  }
  std::string known;
  for (const std::string& n : named_shape_names()) known += (known.empty() ? "" : ", ") + n;
  throw UserError("unknown shape \"" + std::string(name) + "\" (known: " + known +
                  ", or any HxW rectangle up to " + std::to_string(kMaxRectangleSide) + " a side)");
}

std::vector<std::string> named_shape_names() {
  std::vector<std::string> names(std::begin(kRectangles), std::end(kRectangles));
  for (const Drawing& d : letter_drawings()) names.emplace_back(d.name);
  return names;
}

std::vector<Target> shapes_suite() {
  std::vector<Target> suite;
  for (const std::string_view name : kRectangles) {
    suite.push_back(named_shape(name, Colouring::kColumns));
    suite.push_back(named_shape(name, Colouring::kCheckerboard));
  }
  for (const Drawing& d : letter_drawings()) suite.push_back(named_shape(d.name, Colouring::kCheckerboard));
  return suite;
}

}  // namespace mmc::planner

#include "tools/analysis/study/effect_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "tools/analysis/report/svg_text.hpp"

namespace mmc::tools {
namespace {

constexpr double kWidth = 860.0;
constexpr double kLeft = 260.0;  // room for the term names
constexpr double kRight = 40.0;
constexpr double kTop = 50.0;
constexpr double kRow = 26.0;
constexpr double kBottom = 60.0;

}  // namespace

std::string effect_plot_svg(const ModelSummary& model, const std::string& x_label) {
  // The axis spans every interval (clamped to 10⁻³…10³, so a runaway estimate cannot squash the rest).
  double lo = 0.5;
  double hi = 2.0;
  for (const Effect& e : model.effects) {
    lo = std::min(lo, std::max(e.ratio_interval.low, 1e-3));
    hi = std::max(hi, std::min(e.ratio_interval.high, 1e3));
  }
  const double l0 = std::floor(std::log10(lo) * 2.0) / 2.0;
  const double l1 = std::ceil(std::log10(hi) * 2.0) / 2.0;
  const double plot_width = kWidth - kLeft - kRight;
  const auto x_of = [&](double ratio) {
    const double l = std::clamp(std::log10(ratio), l0, l1);
    return kLeft + (l - l0) / (l1 - l0) * plot_width;
  };
  const double height = kTop + kRow * static_cast<double>(std::max<std::size_t>(model.effects.size(), 1)) + kBottom;
  const double bottom = height - kBottom;
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"24\" font-size=\"16\" text-anchor=\"middle\">{3} ({4} instances)</text>\n",
      kWidth, height, kWidth / 2.0, xml_escaped("Effects on " + model.outcome), model.observations);
  // Decade and half-decade ticks, with a grid.
  for (double l = l0; l <= l1 + 1e-9; l += 0.5) {
    const double v = std::pow(10.0, l);
    const double x = x_of(v);
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#e4e4e4\"/>\n", x, kTop - 8.0, bottom);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:.3g}</text>\n", x, bottom + 18.0, v);
  }
  svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#444\" stroke-dasharray=\"4 3\"/>\n",
                     x_of(1.0), kTop - 8.0, bottom);
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", kLeft + plot_width / 2.0, bottom + 44.0,
                     xml_escaped(x_label));
  for (std::size_t k = 0; k < model.effects.size(); ++k) {
    const Effect& e = model.effects[k];
    const double y = kTop + kRow * (static_cast<double>(k) + 0.5);
    const char* colour = e.clear() ? "#1f4e99" : "#a0a0a0";
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\" dominant-baseline=\"middle\">{}</text>\n", kLeft - 10.0,
                       y, xml_escaped(e.term));
    svg += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                       x_of(e.ratio_interval.low), y, x_of(e.ratio_interval.high), y, colour);
    svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4.5\" fill=\"{}\"><title>{}: {:.3f} ({:.3f}–{:.3f})</title></circle>\n",
                       x_of(e.ratio), y, colour, xml_escaped(e.term), e.ratio, e.ratio_interval.low, e.ratio_interval.high);
  }
  if (model.effects.empty()) {
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">no term varied</text>\n", kWidth / 2.0, kTop + kRow / 2.0);
  }
  return svg + "</svg>\n";
}

void write_effect_plot(const ModelSummary& model, const std::string& x_label, const std::filesystem::path& path) {
  std::ofstream out(path);
  out << effect_plot_svg(model, x_label);
  if (!out) throw UserError("cannot write " + path.string());
}

}  // namespace mmc::tools

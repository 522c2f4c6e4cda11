#pragma once
// The effects of a study model as a forest plot in SVG: one row per term, largest first, a dot
// at the ratio per standard deviation and a bar over its 95 % interval, on a log axis with a
// line at 1 (no effect). Clear effects (intervals that miss 1) are dark, the others grey.

#include <filesystem>
#include <string>

#include "tools/analysis/study/study.hpp"

namespace mmc::tools {

/// The plot as an SVG document.
std::string effect_plot_svg(const ModelSummary& model, const std::string& x_label);

/// Writes effect_plot_svg to `path` (a UserError if it cannot).
void write_effect_plot(const ModelSummary& model, const std::string& x_label, const std::filesystem::path& path);

}  // namespace mmc::tools

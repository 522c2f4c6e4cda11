#pragma once
// The side panel of a configuration picture: text, field compass, elevation, legend and
// scale bar (sim/render/picture.hpp). Internal to the picture renderer.

#include <opencv2/core.hpp>

#include "sim/render/picture.hpp"

namespace mmc::sim {

struct PanelFacts {
  int cubes = 0;
  int structures = 0;
};

void draw_panel(cv::Mat& image, const PictureLayout& layout, const Configuration& config,
                const PictureOptions& options, const PictureText& text, PanelFacts facts);

}  // namespace mmc::sim

#pragma once
// Calibration of the field model B = M·I + b₀ from recorded samples: for each sample the coil
// currents that were applied and the magnetometer reading at the workspace centre.
//
// Each sample gives three equations linear in the 12 unknowns (M and b₀), so the fit is one
// linear least-squares problem [Iᵀ 1]·[Mᵀ; b₀ᵀ] = Bᵀ over all samples, solved by SVD. It needs
// currents that excite every channel independently (at least four samples whose currents,
// with a constant, are linearly independent); otherwise the fit is refused.

#include <cstddef>
#include <filesystem>
#include <vector>

#include "coil_driver/channels.hpp"

namespace mmc::coil {

struct CalibrationSample {
  Vec3 current = Vec3::Zero();  // A
  Vec3 field = Vec3::Zero();    // T, measured
};

struct CalibrationFit {
  Mat3 actuation = Mat3::Zero();  // T/A
  Vec3 offset = Vec3::Zero();     // T
  std::vector<Vec3> residuals;    // measured − fitted field, per sample, T
  Vec3 rms_residual = Vec3::Zero();  // per axis, T
  double max_residual = 0.0;      // the largest residual norm, T
  double condition_number = 0.0;  // of the fitted M
};

/// Fits M and b₀. Throws UserError when the samples cannot determine them (too few, or
/// currents that do not span all channels) or the fitted M is unusable (field_model.hpp).
CalibrationFit fit_calibration(const std::vector<CalibrationSample>& samples);

/// Reads samples from a CSV file with the header ix,iy,iz,bx,by,bz (columns in any order;
/// amperes and tesla), one sample a line; blank lines and lines starting with '#' are skipped.
/// Errors are UserErrors naming the file and line.
std::vector<CalibrationSample> read_calibration_csv(const std::filesystem::path& path);

}  // namespace mmc::coil

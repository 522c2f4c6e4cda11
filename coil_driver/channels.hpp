#pragma once
// The three coil channels of the lab: one Helmholtz pair per world axis, x (east), y (north)
// and z (up). Per-channel quantities — currents, limits, temperatures — are Vec3s indexed by
// channel, and a field is a Vec3 in the same world frame.

#include <array>
#include <string_view>

#include <Eigen/Core>

namespace mmc::coil {

inline constexpr int kChannels = 3;
inline constexpr std::array<std::string_view, kChannels> kChannelNames = {"x", "y", "z"};

/// The most current a coil may be configured to carry (docs/formats.md, "Coil files").
inline constexpr double kMaxCoilCurrent = 100.0;  // A
/// The largest field a configuration may command (max_field).
inline constexpr double kMaxCommandedField = 0.1;  // T

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace mmc::coil

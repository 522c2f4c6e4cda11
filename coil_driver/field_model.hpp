#pragma once
// The field model of the coil system: B = M·I + b₀ (docs/architecture.md, "The lab").
//
// M is the 3×3 actuation matrix in tesla per ampere (column k: the field of one ampere in
// channel k) and b₀ the field with every coil off (the earth's field, remanence), in tesla.
// For ideal Helmholtz pairs M is diagonal with k = (4/5)^{3/2}·μ₀·N/R; a real system is
// calibrated (calibration_fit.hpp). The inverse gives the currents of a wanted field,
// I = M⁻¹(B − b₀), so M must be well conditioned: a nearly singular M turns a small field
// request into huge currents and amplifies calibration errors. Such an M is refused.

#include <array>
#include <optional>
#include <string>

#include "coil_driver/channels.hpp"

namespace mmc::coil {

/// Vacuum permeability, T·m/A.
inline constexpr double kMu0 = 1.25663706212e-6;

/// The largest accepted condition number of M (σ_max/σ_min). A three-axis coil system has
/// axes of similar strength (ratios of a few); 1000 means a channel is nearly dead or two
/// channels nearly parallel, which no calibration of a working system produces.
inline constexpr double kMaxConditionNumber = 1e3;

/// One Helmholtz pair: two coaxial coils of `turns` turns each, radius `radius` (metres),
/// spaced by the radius.
struct HelmholtzPair {
  double turns = 0.0;
  double radius = 0.0;
};

/// The centre field per ampere of an ideal Helmholtz pair, T/A: (4/5)^{3/2}·μ₀·N/R.
double helmholtz_gain(const HelmholtzPair& pair);

/// The diagonal actuation matrix of ideal Helmholtz pairs along x, y and z.
Mat3 helmholtz_actuation(const std::array<HelmholtzPair, kChannels>& pairs);

/// The condition number σ_max/σ_min of `m` (infinite when singular).
double condition_number(const Mat3& m);

/// What is wrong with a candidate model, or nullopt when it is usable: non-finite entries, a
/// singular M, or a condition number above kMaxConditionNumber (the message names it).
std::optional<std::string> field_model_problem(const Mat3& actuation, const Vec3& offset);

class FieldModel {
 public:
  /// Requires field_model_problem(actuation, offset) to be nullopt (std::invalid_argument
  /// otherwise: callers that read user input check first and report where the input was).
  FieldModel(const Mat3& actuation, const Vec3& offset);

  const Mat3& actuation() const { return actuation_; }
  const Vec3& offset() const { return offset_; }
  double condition_number() const { return condition_number_; }

  /// B = M·I + b₀.
  Vec3 field(const Vec3& current) const { return actuation_ * current + offset_; }
  /// I = M⁻¹(B − b₀).
  Vec3 currents(const Vec3& field) const { return inverse_ * (field - offset_); }
  /// M⁻¹·v: the currents that add the field v to whatever is there.
  Vec3 currents_for_change(const Vec3& v) const { return inverse_ * v; }

 private:
  Mat3 actuation_;
  Mat3 inverse_;
  Vec3 offset_;
  double condition_number_;
};

}  // namespace mmc::coil

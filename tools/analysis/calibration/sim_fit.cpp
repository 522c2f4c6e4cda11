#include "tools/analysis/calibration/sim_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <nlopt.hpp>

#include "core/error.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace mmc::calibration {
namespace {

struct Bounds {
  double low;
  double high;
  bool logarithmic;
};

Bounds bounds_of(FitParameter p) {
  switch (p) {
    case FitParameter::kNominalFraction: return {0.0, 0.9, false};
    case FitParameter::kFrictionRate: return {0.5, 200.0, true};
    case FitParameter::kMagnetStrength: return {0.05, 50.0, true};
    case FitParameter::kAlignmentStiffness: return {50.0, 1e5, true};
    case FitParameter::kAngularRate: return {0.5, 200.0, true};
  }
  return {0.0, 1.0, false};
}

double& field_of(sim::SimParams& params, FitParameter p) {
  switch (p) {
    case FitParameter::kNominalFraction: return params.friction.nominal_fraction;
    case FitParameter::kFrictionRate: return params.friction.rate;
    case FitParameter::kMagnetStrength: return params.magnet.strength;
    case FitParameter::kAlignmentStiffness: return params.alignment.stiffness;
    case FitParameter::kAngularRate: return params.friction.angular_rate;
  }
  return params.friction.rate;
}

// The optimiser's coordinates: each parameter's logarithm (the nominal fraction as it is) —
// except that when the magnet strength and the friction rate are both fitted, the strength's
// coordinate is log(strength / rate). Slow pulls go at strength / rate, which the data fix far
// better than either alone; searching one coordinate at a time then moves along that ridge
// (the rate, the ratio held) instead of off it.
class Coordinates {
 public:
  explicit Coordinates(const std::vector<FitParameter>& which) : which_(which) {
    const auto strength = std::find(which.begin(), which.end(), FitParameter::kMagnetStrength);
    const auto rate = std::find(which.begin(), which.end(), FitParameter::kFrictionRate);
    if (strength != which.end() && rate != which.end()) {
      ratio_ = static_cast<std::size_t>(strength - which.begin());
      rate_ = static_cast<std::size_t>(rate - which.begin());
    }
  }
  std::size_t size() const { return which_.size(); }
  bool logarithmic(std::size_t k) const { return bounds_of(which_[k]).logarithmic; }
  double low(std::size_t k) const { return ratio_ == k ? std::log(kRatioLow) : to(k, bounds_of(which_[k]).low); }
  double high(std::size_t k) const { return ratio_ == k ? std::log(kRatioHigh) : to(k, bounds_of(which_[k]).high); }
  /// The coordinates of `params`, each within its bounds.
  std::vector<double> of(const sim::SimParams& params) const {
    std::vector<double> x(size());
    for (std::size_t k = 0; k < size(); ++k) {
      const Bounds b = bounds_of(which_[k]);
      x[k] = to(k, std::clamp(value_of(params, which_[k]), b.low, b.high));
    }
    if (ratio_) x[*ratio_] = std::clamp(x[*ratio_] - x[*rate_], low(*ratio_), high(*ratio_));
    return x;
  }
  sim::SimParams apply(sim::SimParams params, const std::vector<double>& x) const {
    for (std::size_t k = 0; k < size(); ++k) field_of(params, which_[k]) = logarithmic(k) ? std::exp(x[k]) : x[k];
    if (ratio_) params.magnet.strength = std::exp(x[*ratio_] + x[*rate_]);
    return params;
  }
  /// How parameter k's coordinate-free value (its logarithm, or itself) changes with each coordinate.
  std::vector<double> gradient(std::size_t k) const {
    std::vector<double> g(size(), 0.0);
    g[k] = 1.0;
    if (ratio_ == k) g[*rate_] = 1.0;
    return g;
  }

 private:
  static constexpr double kRatioLow = 0.005;  // 1/s², strength / rate: 40× below the default to 25× above
  static constexpr double kRatioHigh = 5.0;
  double to(std::size_t k, double value) const { return logarithmic(k) ? std::log(value) : value; }

  std::vector<FitParameter> which_;
  std::optional<std::size_t> ratio_;  // the strength's index when it is fitted as the ratio
  std::optional<std::size_t> rate_;
};

double sum_of_squares(const std::vector<double>& r) {
  double s = 0.0;
  for (const double v : r) s += v * v;
  return s;
}

}  // namespace

std::string_view to_string(FitParameter p) {
  switch (p) {
    case FitParameter::kNominalFraction: return "friction.nominal_fraction";
    case FitParameter::kFrictionRate: return "friction.rate";
    case FitParameter::kMagnetStrength: return "magnet.strength";
    case FitParameter::kAlignmentStiffness: return "alignment.stiffness";
    case FitParameter::kAngularRate: return "friction.angular_rate";
  }
  return "?";
}

std::optional<FitParameter> parse_fit_parameter(std::string_view text) {
  for (const FitParameter p : {FitParameter::kNominalFraction, FitParameter::kFrictionRate, FitParameter::kMagnetStrength,
                               FitParameter::kAlignmentStiffness, FitParameter::kAngularRate}) {
    if (to_string(p) == text) return p;
  }
  return std::nullopt;
}

double value_of(const sim::SimParams& params, FitParameter p) {
  sim::SimParams copy = params;
  return field_of(copy, p);
}

std::vector<double> residuals(const FitProblem& problem, const sim::SimParams& params) {
  sim::Simulator sim(problem.start, params);
  const double h = params.time_step;
  const double r = problem.start.cube_radius;
  std::vector<double> out;
  std::size_t next_command = 0;
  FieldState field = problem.start.field;
  for (const TrackedPoses& seen : problem.observations) {
    // Step until the simulator's time is the observation's (to within half a step).
    while (sim.time() + 0.5 * h <= seen.time) {
      while (next_command < problem.commands.size() && problem.commands[next_command].time <= sim.time() + 0.5 * h) {
        field = problem.commands[next_command++].field;
      }
      sim.set_field(field);
      sim.step();
    }
    for (std::size_t i = 0; i < seen.cubes.size() && i < sim.cube_count(); ++i) {
      if (!seen.cubes[i]) continue;
      const Vec2 d = (sim.cube(i).pose.position - *seen.cubes[i]) / r;
      out.push_back(d.x());
      out.push_back(d.y());
    }
  }
  return out;
}

FitResult fit_sim_params(const FitProblem& problem, const sim::SimParams& start, const FitOptions& options) {
  if (problem.observations.empty() || problem.start.cubes.empty()) {
    throw UserError("calibration: no tracked poses to fit (does the log hold MMC_STATE messages after the motions began?)");
  }
  const std::vector<FitParameter>& which = options.parameters;
  const auto n = static_cast<unsigned>(which.size());
  const Coordinates coordinates(which);
  FitResult result;
  FitProblem working = problem;  // its start corrected below
  std::vector<double> x = coordinates.of(start), low(n), high(n);
  for (unsigned k = 0; k < n; ++k) {
    low[k] = coordinates.low(k);
    high[k] = coordinates.high(k);
  }
  const std::vector<double> first = residuals(working, start);
  result.residuals = static_cast<int>(first.size());
  result.rms_start = std::sqrt(sum_of_squares(first) / std::max<std::size_t>(1, first.size()));
  const auto objective = [&](const std::vector<double>& v) {
    ++result.evaluations;
    return sum_of_squares(residuals(working, coordinates.apply(start, v)));
  };
  double best = sum_of_squares(first);
  // BOBYQA over `free` coordinates (the others held), within [lo, hi]; keeps the best point.
  const auto bobyqa = [&](const std::vector<unsigned>& free, const std::vector<double>& lo, const std::vector<double>& hi,
                          int evaluations) {
    const auto m = static_cast<unsigned>(free.size());
    nlopt::opt opt(nlopt::LN_BOBYQA, m);
    std::vector<double> l(m), h(m), v(m), step(m);
    for (unsigned i = 0; i < m; ++i) {
      l[i] = lo[i];
      h[i] = hi[i];
      v[i] = std::clamp(x[free[i]], lo[i], hi[i]);
      step[i] = 0.25 * (hi[i] - lo[i]);
    }
    opt.set_lower_bounds(l);
    opt.set_upper_bounds(h);
    opt.set_initial_step(step);
    opt.set_xtol_rel(1e-4);
    opt.set_maxeval(std::max(1, evaluations));
    using Objective = decltype(objective);
    struct Context {
      const Objective* of;
      const std::vector<unsigned>* free;
      std::vector<double> base;
    };
    Context context{&objective, &free, x};
    opt.set_min_objective(
        [](const std::vector<double>& w, std::vector<double>&, void* data) {
          auto* c = static_cast<Context*>(data);
          std::vector<double> full = c->base;
          for (std::size_t i = 0; i < w.size(); ++i) full[(*c->free)[i]] = w[i];
          return (*c->of)(full);
        },
        &context);
    double value = best;
    try {
      opt.optimize(v, value);
    } catch (const nlopt::roundoff_limited&) {
      // The best point found stands.
    }
    if (value < best) {
      best = value;
      for (unsigned i = 0; i < m; ++i) x[free[i]] = v[i];
    }
  };
  // The objective has kinks and local minima (a join a step earlier or later): first each
  // parameter alone, on a grid across its range and then refined between the grid points next
  // to the best, twice round; then all together.
  const int budget = std::max(10, options.max_evaluations / static_cast<int>(3 * n + 2));
  constexpr int kGrid = 9;
  const auto grid_value = [&](unsigned k, int g) { return low[k] + (high[k] - low[k]) * g / (kGrid - 1); };
  for (int round = 0; round < 2 && n > 0; ++round) {
    for (unsigned k = 0; k < n; ++k) {
      double best_at = x[k];
      for (int g = 0; g < kGrid; ++g) {
        std::vector<double> v = x;
        v[k] = grid_value(k, g);
        const double value = objective(v);
        if (value < best) {
          best = value;
          best_at = v[k];
        }
      }
      x[k] = best_at;
      const double cell = (high[k] - low[k]) / (kGrid - 1);
      bobyqa({k}, {std::max(low[k], best_at - cell)}, {std::min(high[k], best_at + cell)}, budget);
    }
  }
  std::vector<unsigned> all(n);
  for (unsigned k = 0; k < n; ++k) all[k] = k;
  if (n > 0) bobyqa(all, low, high, 2 * budget);
  // The start is one tracked frame, as noisy as any, and a pull's duration goes with the fifth
  // power of the distance it starts from: its error would pass into the strength. Early on the
  // cubes have hardly moved, so there the mean of the residuals is the start's error; each
  // cube's start is moved by it, and the parameters fitted again, while that fits better.
  for (int round = 0; round < options.start_rounds && n > 0; ++round) {
    const std::vector<double> r = residuals(working, coordinates.apply(start, x));
    std::vector<Vec2> sum(working.start.cubes.size(), Vec2::Zero());
    std::vector<int> count(working.start.cubes.size(), 0);
    std::size_t at = 0;
    for (const TrackedPoses& seen : working.observations) {
      for (std::size_t i = 0; i < seen.cubes.size() && i < sum.size(); ++i) {
        if (!seen.cubes[i]) continue;
        if (seen.time <= options.start_window_s) {
          sum[i] += Vec2(r[at], r[at + 1]);
          ++count[i];
        }
        at += 2;
      }
    }
    // A corrected start is kept only if the refit from it fits the log better: with a camera of
    // little noise the correction is tiny, and can move a join by a step.
    const FitProblem before = working;
    const std::vector<double> x_before = x;
    const double best_before = best;
    for (std::size_t i = 0; i < sum.size(); ++i) {
      if (count[i] > 0) working.start.cubes[i].pose.position -= working.start.cube_radius * sum[i] / count[i];
    }
    best = objective(x);
    bobyqa(all, low, high, 2 * budget);
    if (best >= best_before) {
      working = before;
      x = x_before;
      best = best_before;
      break;
    }
  }
  for (std::size_t i = 0; i < working.start.cubes.size(); ++i) {
    const Vec2 moved = (working.start.cubes[i].pose.position - problem.start.cubes[i].pose.position) / problem.start.cube_radius;
    result.start_shift = std::max(result.start_shift, moved.norm());
  }
  result.params = coordinates.apply(start, x);
  const std::vector<double> fitted = residuals(working, result.params);
  const double ssr = sum_of_squares(fitted);
  result.rms_fitted = std::sqrt(ssr / std::max<std::size_t>(1, fitted.size()));
  // The covariance 2σ²H⁻¹ in the optimiser's coordinates, H the Hessian of the sum of squares
  // by central differences over steps wide enough to step over the kinks (5 % of a value).
  std::vector<double> d(n);
  for (unsigned k = 0; k < n; ++k) d[k] = coordinates.logarithmic(k) ? 0.05 : 0.02;
  const auto f = [&](std::vector<std::pair<unsigned, double>> moves) {
    std::vector<double> v = x;
    for (const auto& [k, by] : moves) v[k] += by;
    return sum_of_squares(residuals(working, coordinates.apply(start, v)));
  };
  Eigen::MatrixXd hessian(n, n);
  for (unsigned i = 0; i < n; ++i) {
    hessian(i, i) = (f({{i, d[i]}}) - 2.0 * ssr + f({{i, -d[i]}})) / (d[i] * d[i]);
    for (unsigned j = 0; j < i; ++j) {
      hessian(i, j) = hessian(j, i) = (f({{i, d[i]}, {j, d[j]}}) - f({{i, d[i]}, {j, -d[j]}}) - f({{i, -d[i]}, {j, d[j]}}) +
                                       f({{i, -d[i]}, {j, -d[j]}})) /
                                      (4.0 * d[i] * d[j]);
    }
  }
  const double dof = std::max(1.0, static_cast<double>(fitted.size()) - n);
  // Variance of parameter k's log (or value): Σ_j (g·V(:, j))²/h_j over the Hessian's eigenpairs
  // (h_j, V(:, j)), g its gradient in the coordinates; a direction the data do not constrain
  // (h_j ≤ 0, or tiny) makes it infinite.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(hessian);
  const double largest = n > 0 ? eigen.eigenvalues().cwiseAbs().maxCoeff() : 0.0;
  for (unsigned k = 0; k < n; ++k) {
    const std::vector<double> g = coordinates.gradient(k);
    const Eigen::VectorXd gradient = Eigen::Map<const Eigen::VectorXd>(g.data(), n);
    double variance = 0.0;
    for (unsigned j = 0; j < n; ++j) {
      const double weight = std::pow(gradient.dot(eigen.eigenvectors().col(j)), 2);
      const double h_j = eigen.eigenvalues()(j);
      if (weight < 1e-9) continue;
      variance += h_j > 1e-9 * largest && h_j > 0.0 ? weight / h_j : std::numeric_limits<double>::infinity();
    }
    const double sd = std::sqrt(variance * 2.0 * ssr / dof);
    const double value = value_of(result.params, which[k]);
    // Plausible values: steps out from the fit along coordinate k (the others held) while the
    // sum of squares stays within 10 % of the fit's.
    double lo = value, hi = value;
    for (const double sign : {-1.0, 1.0}) {
      for (const double by : {0.05, 0.1, 0.2, 0.35, 0.5, 0.7}) {
        const double offset = sign * (coordinates.logarithmic(k) ? by : 0.2 * by);
        if (f({{k, offset}}) > 1.1 * ssr) break;
        std::vector<double> moved = x;
        moved[k] = std::clamp(x[k] + offset, low[k], high[k]);
        const double v = value_of(coordinates.apply(start, moved), which[k]);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    result.values.push_back({which[k], value_of(start, which[k]), value, coordinates.logarithmic(k) ? value * sd : sd, lo, hi});
  }
  return result;
}

double single_cube_step(const sim::SimParams& params, double alpha) {
  Configuration c;
  c.workspace = {0.05, 0.05};
  c.cube_radius = 0.001;
  c.cubes = {{CubeType::kRed, {{0.025, 0.025}, 0.0}, std::nullopt}};
  sim::Simulator sim(c, params);
  const Vec2 before = sim.cube(0).pose.position;
  sim::replay(sim, {PivotWalk{alpha, 4}});
  return (sim.cube(0).pose.position - before).norm() / c.cube_radius / 4.0;
}

}  // namespace mmc::calibration

#include "tools/analysis/calibration/sim_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

#include <Eigen/Dense>
#include <nlopt.hpp>
#include <unsupported/Eigen/NonLinearOptimization>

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

namespace {

// The residuals of `params` from `start` instead of the problem's.
std::vector<double> residuals_from(const Configuration& start, const FitProblem& problem, const sim::SimParams& params) {
  sim::Simulator sim(start, params);
  const double h = params.time_step;
  const double r = start.cube_radius;
  std::vector<double> out;
  std::size_t next_command = 0;
  FieldState field = start.field;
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

// Per cube, the mean residual (r_C) of its observations up to `window` lab seconds.
std::vector<Vec2> early_mean_residuals(const FitProblem& problem, const std::vector<double>& r, double window) {
  const std::size_t cubes = problem.start.cubes.size();
  std::vector<Vec2> sum(cubes, Vec2::Zero());
  std::vector<int> count(cubes, 0);
  std::size_t at = 0;
  for (const TrackedPoses& seen : problem.observations) {
    for (std::size_t i = 0; i < seen.cubes.size() && i < cubes; ++i) {
      if (!seen.cubes[i]) continue;
      if (seen.time <= window) {
        sum[i] += Vec2(r[at], r[at + 1]);
        ++count[i];
      }
      at += 2;
    }
  }
  for (std::size_t i = 0; i < cubes; ++i) sum[i] = count[i] > 0 ? Vec2(sum[i] / count[i]) : Vec2(Vec2::Zero());
  return sum;
}

}  // namespace

std::vector<double> residuals(const FitProblem& problem, const sim::SimParams& params) {
  return residuals_from(problem.start, problem, params);
}

FitResult fit_sim_params(const FitProblem& problem, const sim::SimParams& start, const FitOptions& options) {
  if (problem.observations.empty() || problem.start.cubes.empty()) {
    throw UserError("calibration: no tracked poses to fit (does the log hold MMC_STATE messages after the motions began?)");
  }
  const std::vector<FitParameter>& which = options.parameters;
  const auto n = static_cast<unsigned>(which.size());
  const Coordinates coordinates(which);
  // The optimiser's vector z: the n parameter coordinates, then x and y of every cube's offset
  // (r_C) from its tracked start, held at 0 until the start is fitted.
  const std::size_t cubes = problem.start.cubes.size();
  const auto size = static_cast<unsigned>(n + 2 * cubes);
  std::vector<double> z(size, 0.0), low(size, -options.start_bound), high(size, options.start_bound);
  const std::vector<double> x0 = coordinates.of(start);
  for (unsigned k = 0; k < n; ++k) {
    z[k] = x0[k];
    low[k] = coordinates.low(k);
    high[k] = coordinates.high(k);
  }
  const auto params_of = [&](const std::vector<double>& v) {
    return coordinates.apply(start, std::vector<double>(v.begin(), v.begin() + n));
  };
  const auto start_of = [&](const std::vector<double>& v) {
    Configuration moved = problem.start;
    for (std::size_t i = 0; i < cubes; ++i) moved.cubes[i].pose.position += moved.cube_radius * Vec2(v[n + 2 * i], v[n + 2 * i + 1]);
    return moved;
  };
  const auto residuals_of = [&](const std::vector<double>& v) { return residuals_from(start_of(v), problem, params_of(v)); };
  FitResult result;
  const std::vector<double> first = residuals(problem, start);
  result.residuals = static_cast<int>(first.size());
  result.rms_start = std::sqrt(sum_of_squares(first) / std::max<std::size_t>(1, first.size()));
  const auto objective = [&](const std::vector<double>& v) {
    ++result.evaluations;
    return sum_of_squares(residuals_of(v));
  };
  double best = sum_of_squares(first);
  // BOBYQA over the `free` entries of z (the others held), within [lo, hi]; keeps the best point.
  const auto bobyqa = [&](const std::vector<unsigned>& free, const std::vector<double>& lo, const std::vector<double>& hi,
                          int evaluations) {
    const auto m = static_cast<unsigned>(free.size());
    nlopt::opt opt(nlopt::LN_BOBYQA, m);
    std::vector<double> l(m), h(m), v(m), step(m);
    for (unsigned i = 0; i < m; ++i) {
      l[i] = lo[i];
      h[i] = hi[i];
      v[i] = std::clamp(z[free[i]], lo[i], hi[i]);
      step[i] = 0.25 * (hi[i] - lo[i]);
    }
    opt.set_lower_bounds(l);
    opt.set_upper_bounds(h);
    opt.set_initial_step(step);
    opt.set_xtol_rel(1e-4);
    opt.set_maxeval(std::max(static_cast<int>(2 * m + 2), evaluations));
    using Objective = decltype(objective);
    struct Context {
      const Objective* of;
      const std::vector<unsigned>* free;
      std::vector<double> base;
    };
    Context context{&objective, &free, z};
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
      for (unsigned i = 0; i < m; ++i) z[free[i]] = v[i];
    }
  };
  const auto range = [&](unsigned from, unsigned to) {
    std::vector<unsigned> r;
    for (unsigned k = from; k < to; ++k) r.push_back(k);
    return r;
  };
  const auto picked = [](const std::vector<double>& v, const std::vector<unsigned>& at) {
    std::vector<double> out;
    for (const unsigned k : at) out.push_back(v[k]);
    return out;
  };
  // The objective has kinks and local minima (a join a step earlier or later): first each
  // parameter alone, on a grid across its range and then refined between the grid points next
  // to the best, twice round; then all together.
  const int budget = std::max(10, options.max_evaluations / static_cast<int>(3 * n + 2));
  constexpr int kGrid = 9;
  const auto grid_value = [&](unsigned k, int g) { return low[k] + (high[k] - low[k]) * g / (kGrid - 1); };
  for (int round = 0; round < 2 && n > 0; ++round) {
    for (unsigned k = 0; k < n; ++k) {
      double best_at = z[k];
      for (int g = 0; g < kGrid; ++g) {
        std::vector<double> v = z;
        v[k] = grid_value(k, g);
        const double value = objective(v);
        if (value < best) {
          best = value;
          best_at = v[k];
        }
      }
      z[k] = best_at;
      const double cell = (high[k] - low[k]) / (kGrid - 1);
      bobyqa({k}, {std::max(low[k], best_at - cell)}, {std::min(high[k], best_at + cell)}, budget);
    }
  }
  const std::vector<unsigned> parameters = range(0, n);
  if (n > 0) bobyqa(parameters, picked(low, parameters), picked(high, parameters), 2 * budget);
  // The start is one tracked frame, as noisy as any, and a pull's duration goes with the fifth
  // power of the distance it starts from: its error would pass into the strength. So the start
  // is fitted with the parameters, from a first guess: early on the cubes have hardly moved,
  // and there the mean residual of each cube is its start's error.
  if (options.fit_start && n > 0) {
    const std::vector<double> before = z;
    const double best_before = best;
    const std::vector<Vec2> guess = early_mean_residuals(problem, residuals_of(z), options.start_window_s);
    for (std::size_t i = 0; i < cubes; ++i) {
      z[n + 2 * i] = std::clamp(-guess[i].x(), -options.start_bound, options.start_bound);
      z[n + 2 * i + 1] = std::clamp(-guess[i].y(), -options.start_bound, options.start_bound);
    }
    best = objective(z);
    const std::vector<unsigned> all = range(0, size);
    std::vector<double> lo = low, hi = high;
    for (unsigned k = 0; k < n; ++k) {  // the parameters near their fit: the start is the finer correction
      const double cell = (high[k] - low[k]) / (kGrid - 1);
      lo[k] = std::max(low[k], z[k] - cell);
      hi[k] = std::min(high[k], z[k] + cell);
    }
    bobyqa(all, lo, hi, options.start_evaluations);
    if (best >= best_before) {
      z = before;
      best = best_before;
    }
  }
  // Secant Jacobian of the residuals over `entries` of z, by central differences over steps wide
  // enough to step over the kinks (5 % of a value, 0.02 r_C of a start).
  const auto step_of = [&](unsigned k) { return k >= n ? 0.02 : coordinates.logarithmic(k) ? 0.05 : 0.02; };
  const auto secant_jacobian = [&](const std::vector<double>& at, const std::vector<unsigned>& entries, std::size_t rows) {
    Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(entries.size()));
    for (std::size_t c = 0; c < entries.size(); ++c) {
      const unsigned k = entries[c];
      std::vector<double> up = at, down = at;
      up[k] += step_of(k);
      down[k] -= step_of(k);
      const std::vector<double> r_up = residuals_of(up), r_down = residuals_of(down);
      result.evaluations += 2;
      for (std::size_t i = 0; i < rows && i < r_up.size() && i < r_down.size(); ++i) {
        jacobian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) = (r_up[i] - r_down[i]) / (2.0 * step_of(k));
      }
    }
    return jacobian;
  };
  const std::vector<unsigned> fitted_entries = options.fit_start ? range(0, size) : range(0, n);
  // Near the optimum BOBYQA creeps along the valley of strength, rate and start; Levenberg–
  // Marquardt steps (Eigen's port of MINPACK) on the secant Jacobian go down it.
  if (options.polish_iterations > 0 && n > 0) {
    struct LeastSquares {
      std::function<std::vector<double>(const Eigen::VectorXd&)> point;  // z at the entries' values
      std::function<std::vector<double>(const std::vector<double>&)> residuals;
      std::function<Eigen::MatrixXd(const std::vector<double>&)> jacobian;
      int rows;
      int columns;
      int inputs() const { return columns; }
      int values() const { return rows; }
      int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
        const std::vector<double> r = residuals(point(x));
        f = Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
        return 0;
      }
      int df(const Eigen::VectorXd& x, Eigen::MatrixXd& j) const {
        j = jacobian(point(x));
        return 0;
      }
    };
    const auto rows = static_cast<std::size_t>(result.residuals);  // as many for any parameters
    LeastSquares functor{
        [&](const Eigen::VectorXd& x) {
          std::vector<double> v = z;
          for (std::size_t c = 0; c < fitted_entries.size(); ++c) {
            const unsigned k = fitted_entries[c];
            v[k] = std::clamp(x(static_cast<Eigen::Index>(c)), low[k], high[k]);
          }
          return v;
        },
        [&](const std::vector<double>& v) {
          ++result.evaluations;
          return residuals_of(v);
        },
        [&](const std::vector<double>& v) { return secant_jacobian(v, fitted_entries, rows); },
        static_cast<int>(rows), static_cast<int>(fitted_entries.size())};
    Eigen::LevenbergMarquardt<LeastSquares> lm(functor);
    lm.parameters.factor = 1.0;  // steps within the region the secants were taken over
    lm.parameters.maxfev = 4 * options.polish_iterations;
    Eigen::VectorXd x(static_cast<Eigen::Index>(fitted_entries.size()));
    for (std::size_t c = 0; c < fitted_entries.size(); ++c) x(static_cast<Eigen::Index>(c)) = z[fitted_entries[c]];
    if (lm.minimizeInit(x) != Eigen::LevenbergMarquardtSpace::ImproperInputParameters) {
      for (int iteration = 0; iteration < options.polish_iterations; ++iteration) {
        if (lm.minimizeOneStep(x) != Eigen::LevenbergMarquardtSpace::Running) break;
      }
    }
    const std::vector<double> polished = functor.point(x);
    const double value = sum_of_squares(residuals_of(polished));
    if (value < best) {
      best = value;
      z = polished;
    }
  }
  for (std::size_t i = 0; i < cubes; ++i) result.start_shift = std::max(result.start_shift, Vec2(z[n + 2 * i], z[n + 2 * i + 1]).norm());
  result.params = params_of(z);
  const std::vector<double> fitted = residuals_of(z);
  const double ssr = sum_of_squares(fitted);
  result.rms_fitted = std::sqrt(ssr / std::max<std::size_t>(1, fitted.size()));
  // Gauss–Newton: the covariance σ²(JᵀJ)⁻¹ over every fitted entry of z (the start's too, so
  // that a parameter the start could stand in for gets the wide interval it deserves).
  const auto entries = static_cast<Eigen::Index>(fitted_entries.size());
  const Eigen::MatrixXd jacobian = secant_jacobian(z, fitted_entries, fitted.size());
  const Eigen::MatrixXd information = jacobian.transpose() * jacobian;
  const double dof = std::max(1.0, static_cast<double>(fitted.size()) - static_cast<double>(entries));
  // Variance of parameter k's log (or value): Σ_j (g·V(:, j))²/a_j over the eigenpairs (a_j,
  // V(:, j)) of JᵀJ, g its gradient in z; a direction the data do not constrain (a_j tiny)
  // makes it infinite.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(information);
  const double largest = entries > 0 ? eigen.eigenvalues().cwiseAbs().maxCoeff() : 0.0;
  const auto sum_of_squares_at = [&](unsigned k, double offset) {
    std::vector<double> v = z;
    v[k] += offset;
    return sum_of_squares(residuals_of(v));
  };
  for (unsigned k = 0; k < n; ++k) {
    const std::vector<double> g = coordinates.gradient(k);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(entries);
    for (unsigned j = 0; j < n; ++j) gradient(j) = g[j];
    double variance = 0.0;
    for (Eigen::Index j = 0; j < entries; ++j) {
      const double weight = std::pow(gradient.dot(eigen.eigenvectors().col(j)), 2);
      const double a_j = eigen.eigenvalues()(j);
      if (weight < 1e-9) continue;
      variance += a_j > 1e-9 * largest && a_j > 0.0 ? weight / a_j : std::numeric_limits<double>::infinity();
    }
    const double sd = std::sqrt(variance * ssr / dof);
    const double value = value_of(result.params, which[k]);
    // Plausible values: steps out from the fit along coordinate k (the others held) while the
    // sum of squares stays within 10 % of the fit's.
    double lo = value, hi = value;
    for (const double sign : {-1.0, 1.0}) {
      for (const double by : {0.05, 0.1, 0.2, 0.35, 0.5, 0.7}) {
        const double offset = sign * (coordinates.logarithmic(k) ? by : 0.2 * by);
        if (sum_of_squares_at(k, offset) > 1.1 * ssr) break;
        std::vector<double> moved = z;
        moved[k] = std::clamp(z[k] + offset, low[k], high[k]);
        const double v = value_of(params_of(moved), which[k]);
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

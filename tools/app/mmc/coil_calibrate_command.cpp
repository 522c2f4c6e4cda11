// mmc calibrate-coils samples.csv: least-squares fit of the field model B = M·I + b0.

#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "coil_driver/calibration_file.hpp"
#include "coil_driver/calibration_fit.hpp"
#include "core/error.hpp"
#include "core/file_format.hpp"
#include "core/json_reader.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {
namespace {

std::string fit_text(const coil::CalibrationFit& fit) {
  std::string s = "actuation matrix M (mT/A), rows x y z:\n";
  for (int r = 0; r < 3; ++r) {
    s += fmt::format("  {:10.5f} {:10.5f} {:10.5f}\n", fit.actuation(r, 0) * 1e3, fit.actuation(r, 1) * 1e3,
                     fit.actuation(r, 2) * 1e3);
  }
  s += fmt::format("offset b0 (uT): {:.3f} {:.3f} {:.3f}\n", fit.offset(0) * 1e6, fit.offset(1) * 1e6, fit.offset(2) * 1e6);
  s += fmt::format("condition number of M: {:.3g}\n", fit.condition_number);
  s += fmt::format("residuals over {} samples (uT): rms x {:.3f}, y {:.3f}, z {:.3f}; largest {:.3f}\n",
                   fit.residuals.size(), fit.rms_residual(0) * 1e6, fit.rms_residual(1) * 1e6,
                   fit.rms_residual(2) * 1e6, fit.max_residual * 1e6);
  return s;
}

}  // namespace

int run_calibrate_coils(const Args& args) {
  cli::ArgParser p("mmc calibrate-coils",
                   "Fit the coil field model B = M*I + b0 (T/A, T) by least squares to recorded "
                   "current and magnetometer samples; report the residuals.");
  p.set_epilog(
      "SAMPLES.csv: one sample a line, the currents applied and the magnetometer reading at the\n"
      "workspace centre; lines starting with # are comments. Vary every coil on its own and\n"
      "together; at least 4 samples, better dozens. The calibration file goes into coils.json as\n"
      "\"field_model\": {\"calibration\": \"calibration.json\"}.");
  p.add_positional("SAMPLES.csv", "samples with the header ix,iy,iz,bx,by,bz (amperes, tesla)");
  p.add_option("--out", "CALIBRATION.json", "write the fit as a calibration file for coils.json");
  p.add_flag("--json", "print the calibration JSON instead of text");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const std::string samples = p.positional("SAMPLES.csv");
  const coil::CalibrationFit fit = [&] {
    const std::vector<coil::CalibrationSample> read = coil::read_calibration_csv(samples);
    try {
      return coil::fit_calibration(read);
    } catch (const UserError& e) {
      throw UserError(samples + ": " + e.what());  // say which samples cannot be fitted
    }
  }();
  const nlohmann::json out = coil::calibration_json(fit);
  if (p.has("--out")) write_json_document(p.get("--out"), formats::kCoilCalibration, out);
  if (p.flag("--json")) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << fit_text(fit);
  }
  return cli::kExitOk;
}

}  // namespace mmc::tools

// How long the command line takes to start: `mmc --help`, `mmc describe` of a target, and,
// as the baseline of the same run, `mmc-camera --help`, which loads OpenCV's image codecs and
// video I/O as `mmc` did before they moved there. Each command runs RUNS times (output to
// /dev/null); prints the median and the largest wall time and the mean CPU time (user + system)
// per run, and each command's median against the baseline's.
// Usage: mmc_startup_bench [RUNS]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <spawn.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <vector>

extern char** environ;

namespace {

struct Timing {
  double median_ms = 0.0;
  double max_ms = 0.0;
  double cpu_ms = 0.0;
};

double children_cpu_ms() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  const auto ms = [](timeval t) { return t.tv_sec * 1e3 + t.tv_usec / 1e3; };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

// Runs `args` once with its output discarded; exits the bench if it fails.
void run_once(std::vector<std::string> args) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (spawned != 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "mmc_startup_bench: %s did not run and exit 0\n", args[0].c_str());
    std::exit(1);
  }
}

Timing time_runs(const std::vector<std::string>& args, int runs) {
  std::vector<double> wall;
  const double cpu_before = children_cpu_ms();
  for (int k = 0; k < runs; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    run_once(args);
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(wall.begin(), wall.end());
  return {wall[wall.size() / 2], wall.back(), (children_cpu_ms() - cpu_before) / runs};
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 20;
  if (runs < 1) {
    std::fprintf(stderr, "usage: mmc_startup_bench [RUNS >= 1]\n");
    return 2;
  }
  const std::string mmc = MMC_BINARY;
  const std::string camera = MMC_CAMERA_BINARY;
  const std::string target = MMC_EXAMPLE_TARGET;
  struct Case {
    const char* name;
    std::vector<std::string> args;
  };
  const std::vector<Case> cases = {
      {"mmc-camera --help (baseline)", {camera, "--help"}},
      {"mmc --help", {mmc, "--help"}},
      {"mmc describe l_tetromino.json", {mmc, "describe", target}},
  };
  std::printf("%-32s %10s %10s %10s %12s\n", "command", "median ms", "max ms", "cpu ms", "vs baseline");
  double baseline = 0.0;
  for (const Case& c : cases) {
    const Timing t = time_runs(c.args, runs);
    if (baseline == 0.0) baseline = t.median_ms;
    std::printf("%-32s %10.1f %10.1f %10.1f %11.3fx\n", c.name, t.median_ms, t.max_ms, t.cpu_ms,
                t.median_ms / baseline);
  }
  return 0;
}

#include "tools/app/mmc/command_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/error.hpp"
#include "core/version.hpp"
#include "tools/app/cli/arg_parser.hpp"

namespace mmc::tools {
namespace {

void print_usage(std::ostream& out, std::string_view program, std::string_view description,
                 std::span<const Command> commands) {
  out << "usage: " << program << " <command> [arguments]   (" << program << " <command> --help for details)\n\n"
      << description << "\n\ncommands:\n";
  std::size_t width = std::string_view("--version").size();
  for (const Command& c : commands) width = std::max(width, c.name.size());
  const auto line = [&](std::string_view name, std::string_view summary) {
    out << "  " << name << std::string(width + 2 - name.size(), ' ') << summary << "\n";
  };
  for (const Command& c : commands) line(c.name, c.summary);
  out << "\n";
  line("--version", "print the version");
}

// Replaces this process by `executable` (beside this program) running argv[1...].
int exec_beside(std::string_view program, std::string_view executable, int argc, char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path path = self.parent_path() / executable;
  std::vector<std::string> words = {std::string(executable)};
  words.insert(words.end(), argv + 1, argv + argc);
  std::vector<char*> args;
  for (std::string& w : words) args.push_back(w.data());
  args.push_back(nullptr);
  if (!error) execv(path.c_str(), args.data());
  std::cerr << "error: " << program << " " << argv[1] << " runs in " << path.string()
            << ", which could not be started: " << (error ? error.message() : std::strerror(errno)) << "\n";
  return cli::kExitInternal;
}

}  // namespace

int run_command_line(std::string_view program, std::string_view description, std::span<const Command> commands,
                     int argc, char** argv) {
  const Args all(argv + 1, argv + argc);
  if (all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    print_usage(std::cout, program, description, commands);
    return all.empty() ? cli::kExitUsage : cli::kExitOk;
  }
  if (all[0] == "--version") {
    std::cout << program << " " << mmc_version() << "\n";
    return cli::kExitOk;
  }
  for (const Command& c : commands) {
    if (all[0] != c.name) continue;
    if (c.run == nullptr) return exec_beside(program, c.executable, argc, argv);
    try {
      return c.run(Args(all.begin() + 1, all.end()));
    } catch (const UserError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return cli::kExitUsage;
    } catch (const std::exception& e) {
      std::cerr << "internal error in " << program << " " << c.name << ": " << e.what() << "\n";
      return cli::kExitInternal;
    }
  }
  std::cerr << program << ": unknown command \"" << all[0] << "\"\n\n";
  print_usage(std::cerr, program, description, commands);
  return cli::kExitUsage;
}

}  // namespace mmc::tools

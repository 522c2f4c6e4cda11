#pragma once
// Command-line parsing for the `mmc` subcommands: flags, options with values (required or
// optional, numbers with their bounds), positionals, and a generated --help. Every check runs
// in parse(), before a command does any work; bad arguments throw UsageError, whose message
// names the argument and what it must be.
//
// Our own parser rather than CLI11: it is ~250 lines, and keeps the help layout, the exit
// codes and the UsageError type that every command and its tests share.

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace mmc::cli {

class UsageError : public UserError {
 public:
  using UserError::UserError;
};

/// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // ran, but the job did not succeed (a plan failed, ...)
inline constexpr int kExitUsage = 2;    // bad arguments or input files
inline constexpr int kExitInternal = 70;

/// The numbers a numeric option takes, checked by ArgParser::parse and shown in --help; an
/// open end excludes its value.
struct Range {
  std::optional<double> min;
  std::optional<double> max;
  bool min_open = false;
  bool max_open = false;

  static Range positive() { return {0.0, std::nullopt, true, false}; }
  static Range at_least(double min) { return {min, std::nullopt, false, false}; }
  /// (min, max]
  static Range above_up_to(double min, double max) { return {min, max, true, false}; }
  /// [min, max]
  static Range between(double min, double max) { return {min, max, false, false}; }

  bool contains(double value) const;
  /// "positive", "at least 2", "within (0, 1000]".
  std::string describe() const;
};

class ArgParser {
 public:
  /// `program` is the full command ("mmc describe"); `summary` one line of what it does.
  ArgParser(std::string program, std::string summary);

  /// A switch such as --json.
  void add_flag(const std::string& name, const std::string& help);
  /// An option with a value (--alpha 40 or --alpha=40); without a default it is optional and
  /// `has` tells whether it was given.
  void add_option(const std::string& name, const std::string& metavar, const std::string& help,
                  std::optional<std::string> default_value = std::nullopt, std::optional<Range> range = std::nullopt);
  /// An option that must be given; parse() fails naming it otherwise.
  void add_required_option(const std::string& name, const std::string& metavar, const std::string& help,
                           std::optional<Range> range = std::nullopt);
  /// A required positional argument; a `repeated` one (only the last) takes one or more values.
  void add_positional(const std::string& name, const std::string& help, bool repeated = false);
  /// Free text appended to --help (examples, notes).
  void set_epilog(std::string text) { epilog_ = std::move(text); }

  /// Parses `args` (without the program name) and checks required options and ranges. Returns
  /// false when --help was asked for; the help has then been written to `out`.
  bool parse(const std::vector<std::string>& args, std::ostream& out);

  bool flag(const std::string& name) const;
  bool has(const std::string& name) const;
  std::string get(const std::string& name) const;
  double get_double(const std::string& name) const;
  long long get_int(const std::string& name) const;
  std::string positional(const std::string& name) const;
  /// Every value of a repeated positional argument, in order.
  std::vector<std::string> positionals(const std::string& name) const;
  std::string help() const;

 private:
  struct Spec {
    std::string name;
    std::string metavar;  // empty for a flag
    std::string help;
    std::optional<std::string> default_value;
    bool repeated = false;
    bool required = false;
    std::optional<Range> range = std::nullopt;
  };
  void check(const Spec& option) const;
  const Spec* find_spec(const std::string& name) const;
  [[noreturn]] void usage_error(const std::string& what) const;

  std::string program_;
  std::string summary_;
  std::string epilog_;
  std::vector<Spec> options_;
  std::vector<Spec> positionals_;
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> flags_;
  std::map<std::string, std::vector<std::string>> positional_values_;
};

/// Parses "50x40" into two positive numbers of at most `max`; `what` names the argument in errors.
std::pair<double, double> parse_size(const std::string& text, const std::string& what, double max);

}  // namespace mmc::cli

#include "tools/app/cli/arg_parser.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

namespace mmc::cli {
namespace {

bool parse_double(const std::string& text, double& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

}  // namespace

bool Range::contains(double value) const {
  const bool above = !min || (min_open ? value > *min : value >= *min);
  const bool below = !max || (max_open ? value < *max : value <= *max);
  return above && below;
}

std::string Range::describe() const {
  if (min && !max) {
    if (*min == 0.0 && min_open) return "positive";
    return fmt::format("{} {}", min_open ? "above" : "at least", *min);
  }
  if (max && !min) return fmt::format("{} {}", max_open ? "below" : "at most", *max);
  if (!min) return "any number";
  return fmt::format("within {}{}, {}{}", min_open ? '(' : '[', *min, *max, max_open ? ')' : ']');
}

ArgParser::ArgParser(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {
  add_flag("--help", "show this help and exit");
}

void ArgParser::add_flag(const std::string& name, const std::string& help) {
  options_.push_back({name, "", help, std::nullopt});
}

void ArgParser::add_option(const std::string& name, const std::string& metavar, const std::string& help,
                           std::optional<std::string> default_value, std::optional<Range> range) {
  options_.push_back({name, metavar, help, std::move(default_value), false, false, range});
}

void ArgParser::add_required_option(const std::string& name, const std::string& metavar, const std::string& help,
                                    std::optional<Range> range) {
  options_.push_back({name, metavar, help, std::nullopt, false, true, range});
}

void ArgParser::check(const Spec& option) const {
  if (option.required && !values_.contains(option.name)) usage_error(option.name + " " + option.metavar + " is required");
  if (!option.range || !has(option.name)) return;
  const std::string text = get(option.name);
  double v = 0.0;
  if (!parse_double(text, v)) usage_error(option.name + " expects a number, got \"" + text + "\"");
  if (!option.range->contains(v)) usage_error(option.name + " must be " + option.range->describe() + ", got " + text);
}

void ArgParser::add_positional(const std::string& name, const std::string& help, bool repeated) {
  positionals_.push_back({name, name, help, std::nullopt, repeated});
}

const ArgParser::Spec* ArgParser::find_spec(const std::string& name) const {
  for (const Spec& s : options_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

void ArgParser::usage_error(const std::string& what) const {
  throw UsageError(program_ + ": " + what + " (see " + program_ + " --help)");
}

bool ArgParser::parse(const std::vector<std::string>& args, std::ostream& out) {
  std::size_t next_positional = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.size() > 2 && arg.rfind("--", 0) == 0) {
      const auto eq = arg.find('=');
      const std::string name = arg.substr(0, eq);
      const Spec* spec = find_spec(name);
      if (spec == nullptr) usage_error("unknown option " + name);
      if (spec->metavar.empty()) {
        if (eq != std::string::npos) usage_error(name + " takes no value");
        if (name == "--help") {
          out << help();
          return false;
        }
        flags_[name] = true;
        continue;
      }
      if (values_.contains(name)) usage_error(name + " given twice");
      if (eq != std::string::npos) {
        values_[name] = arg.substr(eq + 1);
      } else {
        if (i + 1 >= args.size()) usage_error(name + " needs a value " + spec->metavar);
        values_[name] = args[++i];
      }
      continue;
    }
    if (next_positional < positionals_.size()) {
      positional_values_[positionals_[next_positional++].name].push_back(arg);
    } else if (!positionals_.empty() && positionals_.back().repeated) {
      positional_values_[positionals_.back().name].push_back(arg);
    } else {
      usage_error("unexpected argument \"" + arg + "\"");
    }
  }
  if (next_positional < positionals_.size()) {
    usage_error("missing argument " + positionals_[next_positional].name);
  }
  for (const Spec& option : options_) check(option);
  return true;
}

bool ArgParser::flag(const std::string& name) const { return flags_.contains(name); }

bool ArgParser::has(const std::string& name) const {
  if (values_.contains(name)) return true;
  const Spec* spec = find_spec(name);
  return spec != nullptr && spec->default_value.has_value();
}

std::string ArgParser::get(const std::string& name) const {
  if (const auto it = values_.find(name); it != values_.end()) return it->second;
  const Spec* spec = find_spec(name);
  if (spec != nullptr && spec->default_value) return *spec->default_value;
  usage_error("missing required option " + name);
}

double ArgParser::get_double(const std::string& name) const {
  const std::string text = get(name);
  double v = 0.0;
  if (!parse_double(text, v)) usage_error(name + " expects a number, got \"" + text + "\"");
  return v;
}

long long ArgParser::get_int(const std::string& name) const {
  const std::string text = get(name);
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end) usage_error(name + " expects an integer, got \"" + text + "\"");
  return v;
}

std::string ArgParser::positional(const std::string& name) const {
  const auto it = positional_values_.find(name);
  if (it == positional_values_.end()) usage_error("missing argument " + name);
  return it->second.front();
}

std::vector<std::string> ArgParser::positionals(const std::string& name) const {
  const auto it = positional_values_.find(name);
  if (it == positional_values_.end()) usage_error("missing argument " + name);
  return it->second;
}

std::string ArgParser::help() const {
  std::ostringstream s;
  s << "usage: " << program_;
  for (const Spec& p : positionals_) s << ' ' << p.name << (p.repeated ? " [" + p.name + " ...]" : "");
  s << " [options]\n\n" << summary_ << "\n";
  if (!positionals_.empty()) {
    s << "\narguments:\n";
    for (const Spec& p : positionals_) s << "  " << p.name << "\n      " << p.help << "\n";
  }
  s << "\noptions:\n";
  for (const Spec& o : options_) {
    s << "  " << o.name;
    if (!o.metavar.empty()) s << ' ' << o.metavar;
    s << "\n      " << o.help;
    if (o.range) s << "; " << o.range->describe();
    if (o.required) s << " (required)";
    if (o.default_value && !o.default_value->empty()) s << " (default: " << *o.default_value << ")";
    s << "\n";
  }
  if (!epilog_.empty()) s << "\n" << epilog_ << "\n";
  return s.str();
}

std::pair<double, double> parse_size(const std::string& text, const std::string& what, double max) {
  const auto x = text.find('x');
  double w = 0.0;
  double h = 0.0;
  if (x == std::string::npos || !parse_double(text.substr(0, x), w) ||
      !parse_double(text.substr(x + 1), h) || !(w > 0.0 && w <= max) || !(h > 0.0 && h <= max)) {
    throw UsageError(what + fmt::format(": expected WIDTHxHEIGHT with positive numbers up to {}, got \"", max) +
                     text + "\"");
  }
  return {w, h};
}

}  // namespace mmc::cli

#include "planner/results_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "core/error.hpp"

namespace mmc::planner {
namespace {

bool blank(std::string_view text) { return text.find_first_not_of(" \t\r") == std::string_view::npos; }

std::string system_error(const std::filesystem::path& path, std::string_view doing) {
  return path.string() + ": cannot " + std::string(doing) + ": " + std::strerror(errno);
}

}  // namespace

ResultsContents read_results_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path.string() + ": cannot open the results file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  ResultsContents contents;
  contents.kept_bytes = text.size();
  std::size_t begin = 0;
  for (std::size_t number = 1; begin < text.size(); ++number) {
    const std::size_t newline = text.find('\n', begin);
    const bool last_unterminated = newline == std::string::npos;
    const std::size_t end = last_unterminated ? text.size() : newline;
    const std::string_view line = std::string_view(text).substr(begin, end - begin);
    const std::string where = path.string() + ":" + std::to_string(number);
    if (!blank(line)) {
      nlohmann::json value = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
      if (value.is_discarded()) {
        if (last_unterminated) {
          // Cut short by a killed run: not data, and planned again on resume.
          contents.incomplete_line = number;
          contents.kept_bytes = begin;
          break;
        }
        throw UserError(where + ": not a JSON object (a line of an experiment results file is one JSON object)");
      }
      contents.lines.push_back({number, experiment_record_from_json(JsonReader(value, where))});
    }
    contents.missing_final_newline = last_unterminated;
    begin = last_unterminated ? text.size() : newline + 1;
  }
  return contents;
}

ResultsWriter::ResultsWriter(std::filesystem::path path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw UserError(system_error(path_, "open the results file for writing"));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    errno = error;
    if (error == EWOULDBLOCK) {
      throw UserError(path_.string() + ": another run is writing this results file; give each run its own --out");
    }
    throw UserError(system_error(path_, "lock the results file"));
  }
  try {
    existing_ = read_results_file(path_);
    if (existing_.incomplete_line != 0) {
      if (::ftruncate(fd_, static_cast<off_t>(existing_.kept_bytes)) != 0) {
        throw UserError(system_error(path_, "cut off the incomplete last line"));
      }
    } else if (existing_.missing_final_newline) {
      write_all("\n");
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

ResultsWriter::~ResultsWriter() { ::close(fd_); }

void ResultsWriter::append(const ExperimentRecord& record) { write_all(to_json(record).dump() + "\n"); }

void ResultsWriter::write_all(const std::string& bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw UserError(system_error(path_, "write the results file"));
    written += static_cast<std::size_t>(n);
  }
}

}  // namespace mmc::planner

#include "core/json_lines.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "core/error.hpp"

namespace mmc {
namespace {

bool blank(std::string_view text) { return text.find_first_not_of(" \t\r") == std::string_view::npos; }

// Whether a line that is not JSON is the beginning of a JSON object cut short, as a killed run
// leaves it: it opens an object and the parser runs out of input before finding anything wrong.
bool cut_short_object(std::string_view line) {
  if (line[line.find_first_not_of(" \t\r")] != '{') return false;
  try {
    [[maybe_unused]] const nlohmann::json parsed = nlohmann::json::parse(line);
    return false;
  } catch (const nlohmann::json::parse_error& e) {
    return e.byte > line.size();
  }
}

std::string system_error(const std::filesystem::path& path, std::string_view doing) {
  return path.string() + ": cannot " + std::string(doing) + ": " + std::strerror(errno);
}

}  // namespace

JsonLinesContents read_json_lines(const std::filesystem::path& path, const std::string& what) {
  // A directory opens as an empty stream and would read as an empty file.
  if (std::filesystem::is_directory(path)) throw UserError(path.string() + ": a directory, not " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path.string() + ": cannot open " + what);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  JsonLinesContents contents;
  contents.kept_bytes = text.size();
  std::size_t begin = 0;
  for (std::size_t number = 1; begin < text.size(); ++number) {
    const std::size_t newline = text.find('\n', begin);
    const bool last_unterminated = newline == std::string::npos;
    const std::size_t end = last_unterminated ? text.size() : newline;
    const std::string_view line = std::string_view(text).substr(begin, end - begin);
    if (!blank(line)) {
      nlohmann::json value = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
      if (value.is_discarded()) {
        if (last_unterminated && cut_short_object(line)) {
          // Cut short by a killed run: not data, and done again on resume.
          contents.incomplete_line = number;
          contents.kept_bytes = begin;
          break;
        }
        throw UserError(path.string() + ":" + std::to_string(number) + ": not a JSON object (a line of " + what +
                        " is one JSON object)");
      }
      contents.lines.push_back({number, std::move(value)});
    }
    contents.missing_final_newline = last_unterminated;
    begin = last_unterminated ? text.size() : newline + 1;
  }
  return contents;
}

JsonLinesWriter::JsonLinesWriter(std::filesystem::path path, const std::string& what) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw UserError(system_error(path_, "open " + what + " for writing"));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    errno = error;
    if (error == EWOULDBLOCK) {
      throw UserError(path_.string() + ": another run is writing this file; give each run its own --out");
    }
    throw UserError(system_error(path_, "lock " + what));
  }
  try {
    existing_ = read_json_lines(path_, what);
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

JsonLinesWriter::~JsonLinesWriter() { ::close(fd_); }

void JsonLinesWriter::append(const nlohmann::ordered_json& value) { write_all(value.dump() + "\n"); }

void JsonLinesWriter::write_all(const std::string& bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw UserError(system_error(path_, "write"));
    written += static_cast<std::size_t>(n);
  }
}

}  // namespace mmc

// The progress line of long commands (tools/app/cli/progress_line.hpp): shown in place on a
// terminal, nothing at all on a pipe, and the duration format of progress and summaries.

#include "tools/app/cli/progress_line.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

namespace mmc::cli {
namespace {

// Points stderr at `fd` for its lifetime and restores it after.
class StderrRedirect {
 public:
  explicit StderrRedirect(int fd) : saved_(::dup(STDERR_FILENO)) {
    std::fflush(stderr);
    ::dup2(fd, STDERR_FILENO);
  }
  ~StderrRedirect() {
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
  StderrRedirect(const StderrRedirect&) = delete;
  StderrRedirect& operator=(const StderrRedirect&) = delete;

 private:
  int saved_;
};

// Everything readable from `fd` now (non-blocking).
std::string drain(int fd) {
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  std::string text;
  char buffer[256];
  ssize_t n;
  while ((n = ::read(fd, buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

TEST(ProgressLine, IsSilentOnAPipe) {
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  {
    const StderrRedirect redirect(pipe_fds[1]);
    ProgressLine line;
    EXPECT_FALSE(line.enabled());
    line.show("3 of 10 done");
  }
  ::close(pipe_fds[1]);
  EXPECT_EQ(drain(pipe_fds[0]), "");
  ::close(pipe_fds[0]);
}

TEST(ProgressLine, RewritesOneLineOnATerminalAndEndsIt) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const int terminal = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
  ASSERT_GE(terminal, 0);
  {
    const StderrRedirect redirect(terminal);
    ProgressLine line;
    EXPECT_TRUE(line.enabled());
    line.show("1 of 2");
    line.show("2 of 2");
  }
  ::close(terminal);
  const std::string seen = drain(master);
  ::close(master);
  // Each update returns to the line start and clears what is left; the end starts a new line
  // (the terminal may turn "\n" into "\r\n").
  EXPECT_NE(seen.find("\r1 of 2\033[K"), std::string::npos) << seen;
  EXPECT_NE(seen.find("\r2 of 2\033[K"), std::string::npos) << seen;
  EXPECT_EQ(seen.back(), '\n') << seen;
  EXPECT_EQ(seen.find("1 of 2\n"), std::string::npos) << "a line break between updates: " << seen;
}

TEST(DurationText, MinutesAndSecondsBelowAnHourThenHoursAndMinutes) {
  EXPECT_EQ(duration_text(0.0), "0m00s");
  EXPECT_EQ(duration_text(7.4), "0m07s");
  EXPECT_EQ(duration_text(59.6), "1m00s");
  EXPECT_EQ(duration_text(200.0), "3m20s");
  EXPECT_EQ(duration_text(3599.4), "59m59s");
  EXPECT_EQ(duration_text(3600.0), "1h00m");
  EXPECT_EQ(duration_text(3900.0), "1h05m");
  EXPECT_EQ(duration_text(36.0 * 3600.0 + 61.0), "36h01m");
}

}  // namespace
}  // namespace mmc::cli

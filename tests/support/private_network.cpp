#include "tests/support/private_network.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tools/lab/process/private_network.hpp"

namespace mmc::testing {

NamespacedRun run_in_private_network(const std::function<int()>& body) {
  int report[2];
  if (pipe(report) != 0) return {std::string("pipe: ") + std::strerror(errno), -1};
  const pid_t pid = fork();
  if (pid < 0) return {std::string("fork: ") + std::strerror(errno), -1};
  if (pid == 0) {
    close(report[0]);
    const auto why = process::enter_private_network();
    const std::string message = why.value_or("");
    const char ok = why ? 'n' : 'y';
    (void)!write(report[1], &ok, 1);
    (void)!write(report[1], message.data(), message.size());
    close(report[1]);
    _exit(why ? 0 : body());
  }
  close(report[1]);
  std::string text;
  char buffer[256];
  for (ssize_t n; (n = read(report[0], buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
  close(report[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (text.empty()) return {"child died before entering the namespace", -1};
  if (text[0] == 'n') return {text.substr(1), -1};
  return {std::nullopt, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)};
}

}  // namespace mmc::testing

#include "tests/support/private_network.hpp"

#include <arpa/inet.h>
#include <net/if.h>
#include <net/route.h>
#include <netinet/in.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace mmc::testing {
namespace {

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

// Maps the current user to root in a new user namespace, so that unprivileged users can make a
// network namespace too.
bool enter_user_namespace() {
  const uid_t uid = getuid();
  const gid_t gid = getgid();
  if (unshare(CLONE_NEWUSER | CLONE_NEWNET) != 0) return false;
  std::ofstream("/proc/self/setgroups") << "deny";
  std::ofstream("/proc/self/uid_map") << "0 " << uid << " 1";
  std::ofstream("/proc/self/gid_map") << "0 " << gid << " 1";
  return true;
}

}  // namespace

std::optional<std::string> enter_private_network() {
  if (unshare(CLONE_NEWNET) != 0) {
    const std::string first = errno_text("unshare(CLONE_NEWNET)");
    if (!enter_user_namespace()) return first + "; with a user namespace: " + std::strerror(errno);
  }
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return errno_text("socket");
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, "lo", IFNAMSIZ - 1);
  if (ioctl(fd, SIOCGIFFLAGS, &ifr) != 0) {
    close(fd);
    return errno_text("SIOCGIFFLAGS lo");
  }
  ifr.ifr_flags = static_cast<short>(ifr.ifr_flags | IFF_UP | IFF_MULTICAST);
  if (ioctl(fd, SIOCSIFFLAGS, &ifr) != 0) {
    close(fd);
    return errno_text("SIOCSIFFLAGS lo up multicast");
  }
  rtentry route{};
  auto* dst = reinterpret_cast<sockaddr_in*>(&route.rt_dst);
  dst->sin_family = AF_INET;
  dst->sin_addr.s_addr = htonl(0xE0000000);  // 224.0.0.0
  auto* mask = reinterpret_cast<sockaddr_in*>(&route.rt_genmask);
  mask->sin_family = AF_INET;
  mask->sin_addr.s_addr = htonl(0xF0000000);  // /4
  char device[] = "lo";
  route.rt_dev = device;
  route.rt_flags = RTF_UP;
  if (ioctl(fd, SIOCADDRT, &route) != 0 && errno != EEXIST) {
    close(fd);
    return errno_text("SIOCADDRT 224.0.0.0/4 dev lo");
  }
  close(fd);
  return std::nullopt;
}

NamespacedRun run_in_private_network(const std::function<int()>& body) {
  int report[2];
  if (pipe(report) != 0) return {errno_text("pipe"), -1};
  const pid_t pid = fork();
  if (pid < 0) return {errno_text("fork"), -1};
  if (pid == 0) {
    close(report[0]);
    const auto why = enter_private_network();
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

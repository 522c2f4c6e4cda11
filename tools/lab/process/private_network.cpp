#include "tools/lab/process/private_network.hpp"

#include <arpa/inet.h>
#include <net/if.h>
#include <net/route.h>
#include <netinet/in.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace mmc::process {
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

}  // namespace mmc::process

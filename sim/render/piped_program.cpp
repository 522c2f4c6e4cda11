#include "sim/render/piped_program.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.hpp"

extern char** environ;

namespace mmc::sim {
namespace {

std::string read_all(int fd) {
  std::string text;
  if (lseek(fd, 0, SEEK_SET) < 0) return text;
  char buffer[4096];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

// Closes `fd` when it is open and marks it closed.
void close_fd(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

}  // namespace

PipedProgram::PipedProgram(ProgramSpec program, std::vector<std::string> arguments, std::string what)
    : program_(std::move(program)), what_(std::move(what)) {
  const std::string cannot_start = what_ + ": cannot start " + program_.name + ": ";
  int sockets[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
    throw UserError(cannot_start + std::strerror(errno));
  }
  input_ = sockets[0];
  messages_ = memfd_create("program-messages", MFD_CLOEXEC);
  if (messages_ < 0) {
    const int error = errno;
    close_fd(input_);
    close(sockets[1]);
    throw UserError(cannot_start + std::strerror(error));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sockets[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, messages_, STDERR_FILENO);
  arguments.insert(arguments.begin(), program_.name);
  std::vector<char*> argv;
  for (std::string& a : arguments) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int spawned = posix_spawnp(&pid_, program_.name.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(sockets[1]);
  if (spawned != 0) {
    pid_ = -1;
    close_fd(input_);
    close_fd(messages_);
    throw UserError(what_ + ": " + program_.purpose + " needs the " + program_.name + " program, which could not be started (" +
                    std::strerror(spawned) + "); install it with apt-get install " + program_.package);
  }
}

PipedProgram::~PipedProgram() {
  try {
    finish();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
}

void PipedProgram::write(const void* data, std::size_t size) {
  if (pid_ < 0) throw std::logic_error("PipedProgram::write: " + what_ + " is finished");
  const auto* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t sent = send(input_, bytes, size, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent < 0) fail(program_.name + " stopped taking input (" + std::strerror(errno) + ")");
    bytes += sent;
    size -= static_cast<std::size_t>(sent);
  }
}

void PipedProgram::finish() {
  if (pid_ < 0) return;
  const int status = wait_for_exit();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) fail(program_.name + " failed");
  close_fd(messages_);
}

int PipedProgram::wait_for_exit() {
  close_fd(input_);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return status;
}

void PipedProgram::fail(const std::string& why) {
  if (pid_ >= 0) wait_for_exit();
  const std::string messages = messages_ >= 0 ? read_all(messages_) : "";
  close_fd(messages_);
  throw UserError(what_ + ": " + why + (messages.empty() ? "" : ": " + messages));
}

}  // namespace mmc::sim

// Running `dot` (Graphviz.hpp): posix_spawn with its stdin a socket (so that writing to a program
// that died early is EPIPE, not SIGPIPE) and stdout and stderr pipes, all three served by one poll loop.
#include "Graphviz.hpp"

#include "mrsc/model/Errors.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string_view>

extern char** environ;

namespace mrsc::cli {
namespace {

[[noreturn]] void fail(const std::string& what) { throw ResourceError("--svg: " + what); }

// Closes a descriptor once, on every way out.
struct Fd {
  int fd = -1;
  ~Fd() { close(); }
  void close() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

}  // namespace

std::optional<std::string> find_graphviz_dot() {
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "";
  while (true) {
    const std::size_t colon = dirs.find(':');
    std::string dir(dirs.substr(0, colon));
    if (dir.empty()) dir = ".";  // an empty PATH entry is the current directory
    const std::string candidate = dir + "/dot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    dirs.remove_prefix(colon + 1);
  }
}

std::string require_graphviz_dot(const std::string& option) {
  if (auto dot = find_graphviz_dot()) return *dot;
  throw InputError(option + " needs Graphviz's `dot` program, which is not on PATH: install the Debian package " +
                   kGraphvizPackage + " (apt-get install " + kGraphvizPackage + "), or write --dot FILE and draw it elsewhere");
}

std::string render_svg(const std::string& dot_program, const std::string& dot_text) {
  int in[2], out[2], err[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in) != 0) fail(std::string("cannot make a socket: ") + std::strerror(errno));
  Fd in_r{in[0]}, in_w{in[1]};
  if (::pipe2(out, O_CLOEXEC) != 0) fail(std::string("cannot make a pipe: ") + std::strerror(errno));
  Fd out_r{out[0]}, out_w{out[1]};
  if (::pipe2(err, O_CLOEXEC) != 0) fail(std::string("cannot make a pipe: ") + std::strerror(errno));
  Fd err_r{err[0]}, err_w{err[1]};

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_r.fd, 0);
  posix_spawn_file_actions_adddup2(&actions, out_w.fd, 1);
  posix_spawn_file_actions_adddup2(&actions, err_w.fd, 2);
  std::string arg0 = dot_program, arg1 = "-Tsvg";
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, dot_program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) fail("cannot run " + dot_program + ": " + std::strerror(spawned));
  in_r.close();
  out_w.close();
  err_w.close();

  std::string svg, messages;
  std::size_t written = 0;
  if (dot_text.empty()) in_w.close();
  char buf[65536];
  while (out_r.fd >= 0 || err_r.fd >= 0) {
    pollfd fds[3];
    nfds_t n = 0;
    if (in_w.fd >= 0) fds[n++] = {in_w.fd, POLLOUT, 0};
    if (out_r.fd >= 0) fds[n++] = {out_r.fd, POLLIN, 0};
    if (err_r.fd >= 0) fds[n++] = {err_r.fd, POLLIN, 0};
    if (::poll(fds, n, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (nfds_t k = 0; k < n; ++k) {
      if (fds[k].revents == 0) continue;
      if (fds[k].fd == in_w.fd) {
        const ssize_t w = ::send(in_w.fd, dot_text.data() + written, dot_text.size() - written, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (w > 0) written += static_cast<std::size_t>(w);
        if ((w < 0 && errno != EAGAIN && errno != EINTR) || written == dot_text.size()) in_w.close();  // done, or dot stopped reading
      } else {
        Fd& from = fds[k].fd == out_r.fd ? out_r : err_r;
        const ssize_t r = ::read(from.fd, buf, sizeof buf);
        if (r > 0) (&from == &out_r ? svg : messages).append(buf, static_cast<std::size_t>(r));
        else if (r == 0 || errno != EINTR) from.close();
      }
    }
  }
  in_w.close();
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || written != dot_text.size())
    fail(dot_program + " -Tsvg did not succeed" + (messages.empty() ? std::string() : ": " + messages));
  return svg;
}

}  // namespace mrsc::cli

// run_program (see subprocess.hpp): posix_spawn with pipes and a poll loop, so that neither
// side blocks on a full pipe and the time limit holds while dot reads or writes.
#include "cli/subprocess.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

extern char** environ;

namespace quasar::cli {
namespace {

/// Closes a descriptor once (and marks it closed).
void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

/// Feeds input and drains output until the program closes its stdout or time runs out.
/// Returns false on the time limit.
bool pump(int& in_w, int& out_r, const std::string& input, std::string& output,
          std::chrono::steady_clock::time_point deadline) {
  std::size_t sent = 0;
  if (input.empty()) close_fd(in_w);
  char buf[65536];
  while (out_r >= 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) return false;
    pollfd fds[2];
    nfds_t n = 0;
    fds[n++] = {out_r, POLLIN, 0};
    if (in_w >= 0) fds[n++] = {in_w, POLLOUT, 0};
    const int ready = ::poll(fds, n, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno != EINTR) return true;
    if (ready <= 0) continue;
    if (n == 2 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t w = ::write(in_w, input.data() + sent, input.size() - sent);
      if (w > 0) sent += std::size_t(w);
      if (w < 0 && errno != EAGAIN && errno != EINTR) sent = input.size();  // EPIPE: it quit
      if (sent == input.size()) close_fd(in_w);
    }
    if (fds[0].revents & (POLLIN | POLLERR | POLLHUP)) {
      const ssize_t r = ::read(out_r, buf, sizeof buf);
      if (r > 0) output.append(buf, std::size_t(r));
      if (r == 0 || (r < 0 && errno != EAGAIN && errno != EINTR)) close_fd(out_r);
    }
  }
  return true;
}

}  // namespace

ProgramRun run_program(const std::vector<std::string>& argv, const std::string& input,
                       double timeout_seconds) {
  ProgramRun run;
  int in[2], out[2];
  if (::pipe2(in, O_CLOEXEC) != 0) {
    run.error = std::strerror(errno);
    return run;
  }
  if (::pipe2(out, O_CLOEXEC) != 0) {
    run.error = std::strerror(errno);
    ::close(in[0]);
    ::close(in[1]);
    return run;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, in[0], 0);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, argv.at(0).c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(in[0]);
  ::close(out[1]);
  int in_w = in[1], out_r = out[0];
  if (rc != 0) {
    run.error = std::strerror(rc);
    close_fd(in_w);
    close_fd(out_r);
    return run;
  }
  run.started = true;
  ::fcntl(in_w, F_SETFL, ::fcntl(in_w, F_GETFL) | O_NONBLOCK);
  ::fcntl(out_r, F_SETFL, ::fcntl(out_r, F_GETFL) | O_NONBLOCK);
  // A program that quits before reading all its input must not kill quasar by SIGPIPE.
  struct sigaction ignore {
  }, old{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(std::min(timeout_seconds, 1e7)));
  run.timed_out = !pump(in_w, out_r, input, run.output, deadline);
  close_fd(in_w);
  close_fd(out_r);
  // It may close its stdout and go on running: the time limit covers its exit too.
  int status = 0;
  while (!run.timed_out) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid || (w < 0 && errno != EINTR)) break;
    if (std::chrono::steady_clock::now() >= deadline)
      run.timed_out = true;
    else
      ::usleep(5000);
  }
  if (run.timed_out) {
    ::kill(pid, SIGKILL);
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  ::sigaction(SIGPIPE, &old, nullptr);
  if (!run.timed_out && WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  return run;
}

}  // namespace quasar::cli

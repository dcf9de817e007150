#include "app/ChildProcess.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "app/StopSignal.hpp"
#include "core/support/InputError.hpp"

namespace asmplan::app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// A descriptor that becomes readable when the child ends (Linux 5.3), or -1.
int openPidFd(pid_t pid) {
#ifdef SYS_pidfd_open
  return static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
#else
  (void)pid;
  return -1;
#endif
}

// Waits for the child up to `ms` milliseconds. True when it has ended (it
// is then reaped by wait4).
bool waitFor(int pidfd, int ms) {
  if (pidfd < 0) {  // no pidfd: look every 10 ms
    ::usleep(static_cast<useconds_t>(std::clamp(ms, 0, 10)) * 1000);
    return false;
  }
  pollfd p{pidfd, POLLIN, 0};
  const int n = ::poll(&p, 1, ms);
  return n > 0;
}

}  // namespace

fs::path asmplanBinary() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("/proc/self/exe", "", "cannot be read: the batch needs it to run its stages");
  return self;
}

ChildOutcome runChild(const fs::path& binary, const std::vector<std::string>& arguments, const fs::path& out,
                      const fs::path& err, double timeoutSeconds) {
  std::vector<std::string> args{binary.string()};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const int outFd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (outFd < 0) throw InputError(out.string(), "", std::string("cannot be written: ") + std::strerror(errno));
  const int errFd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (errFd < 0) {
    ::close(outFd);
    throw InputError(err.string(), "", std::string("cannot be written: ") + std::strerror(errno));
  }
  const auto start = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec.
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) ::dup2(in, 0);
    ::dup2(outFd, 1);
    ::dup2(errFd, 2);
    sigset_t none;
    sigemptyset(&none);
    ::pthread_sigmask(SIG_SETMASK, &none, nullptr);  // the stop watcher blocks them in this process
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  const int forkErrno = errno;
  ::close(outFd);
  ::close(errFd);
  if (pid < 0) throw InputError(binary.string(), "", std::string("cannot be started: ") + std::strerror(forkErrno));

  ChildOutcome o;
  const int pidfd = openPidFd(pid);
  const Clock::time_point deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::min(timeoutSeconds, 1e9)));
  Clock::time_point killAt{};
  int status = 0;
  rusage usage{};
  for (;;) {
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) break;
    const auto now = Clock::now();
    if (!o.stopped && stopRequested()) {
      o.stopped = true;
      ::kill(pid, SIGTERM);
      killAt = now + std::chrono::seconds(5);
    }
    if (!o.timedOut && !o.stopped && timeoutSeconds > 0 && now >= deadline) {
      o.timedOut = true;
      ::kill(pid, SIGTERM);
      killAt = now + std::chrono::seconds(5);
    }
    if ((o.timedOut || o.stopped) && killAt != Clock::time_point{} && now >= killAt) {
      ::kill(pid, SIGKILL);
      killAt = Clock::time_point{};
    }
    // Wakes at once when the child ends; else looks at Ctrl-C and the clock
    // again at least every 50 ms, and at the deadline.
    auto untilMs = [&](Clock::time_point t) {
      return static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(t - now).count()) + 1;
    };
    int ms = 50;
    if (timeoutSeconds > 0 && !o.timedOut) ms = std::clamp(untilMs(deadline), 0, ms);
    if (killAt != Clock::time_point{}) ms = std::clamp(untilMs(killAt), 0, ms);
    waitFor(pidfd, ms);
  }
  if (pidfd >= 0) ::close(pidfd);
  o.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  o.peakBytes = static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;
  if (WIFEXITED(status)) o.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  return o;
}

}  // namespace asmplan::app

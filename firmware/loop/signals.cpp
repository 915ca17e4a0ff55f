#include "loop/signals.h"

#include <poll.h>
#include <pthread.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

namespace stiffis::firmware {

ControlSignals::~ControlSignals() {
  if (fd_ >= 0) ::close(fd_);
}

bool ControlSignals::open() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGHUP);
  sigaddset(&set, SIGUSR1);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return false;
  fd_ = signalfd(-1, &set, SFD_CLOEXEC | SFD_NONBLOCK);
  return fd_ >= 0;
}

SignalEvent ControlSignals::wait(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = poll(&p, 1, timeout_ms);
  if (ready < 0) return errno == EINTR ? SignalEvent::kNone : SignalEvent::kError;
  if (ready == 0) return SignalEvent::kNone;
  signalfd_siginfo info{};
  const ssize_t n = read(fd_, &info, sizeof info);
  if (n != static_cast<ssize_t>(sizeof info)) {
    return (n < 0 && errno == EAGAIN) ? SignalEvent::kNone : SignalEvent::kError;
  }
  switch (info.ssi_signo) {
    case SIGHUP:
      last_name_ = "SIGHUP";
      return SignalEvent::kReload;
    case SIGUSR1:
      last_name_ = "SIGUSR1";
      return SignalEvent::kReport;
    case SIGINT:
      last_name_ = "SIGINT";
      return SignalEvent::kStop;
    case SIGTERM:
      last_name_ = "SIGTERM";
      return SignalEvent::kStop;
    default:
      return SignalEvent::kNone;
  }
}

}  // namespace stiffis::firmware

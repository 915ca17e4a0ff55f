#pragma once
// Signals as events on a descriptor (signalfd): SIGHUP asks for a rule reload, SIGUSR1 for the
// statistics (the summary, without stopping), SIGINT and SIGTERM for a clean stop.
// block_control_signals() must run in the main thread BEFORE any other thread starts, so that every
// thread inherits the mask and only the signalfd ever sees them (no handler runs inside the
// real-time cycle, no EINTR there).

namespace stiffis::firmware {

/// What the main thread should do.
enum class SignalEvent {
  kNone,    ///< timeout, nothing arrived
  kReload,  ///< SIGHUP
  kReport,  ///< SIGUSR1
  kStop,    ///< SIGINT or SIGTERM
  kError,   ///< the signalfd failed (errno is set)
};

class ControlSignals {
 public:
  ControlSignals() = default;
  ~ControlSignals();
  ControlSignals(const ControlSignals&) = delete;
  ControlSignals& operator=(const ControlSignals&) = delete;

  /// Block SIGHUP, SIGUSR1, SIGINT, SIGTERM in the calling thread (inherited by threads created
  /// later) and open the signalfd. False (errno set) on failure.
  bool open();
  /// Wait up to `timeout_ms` (-1 = forever) for one signal.
  SignalEvent wait(int timeout_ms);
  /// Name of the last signal received ("SIGHUP", ...), for the log.
  [[nodiscard]] const char* last_signal_name() const { return last_name_; }
  /// The descriptor (for a caller's own poll set), -1 when closed.
  [[nodiscard]] int fd() const { return fd_; }

 private:
  int fd_ = -1;
  const char* last_name_ = "";
};

}  // namespace stiffis::firmware

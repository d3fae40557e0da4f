#pragma once
// SIGINT and SIGTERM for the long commands (run, synth, evaluate, sweep, regress). A job
// scheduler (Slurm's scancel, a CI timeout) sends SIGTERM to the parent alone, a terminal sends
// SIGINT; either way a command must stop its children, leave nothing that looks complete, say in
// one line what was kept, and exit with 128 + the signal's number (130 for SIGINT, 143 for
// SIGTERM), as shells report a process killed by that signal.
//
// The signals are blocked in every thread and received by one watcher thread (sigwait), so
// the reaction runs as ordinary code, not in a signal handler; the simulation itself stays
// single-threaded and never sees them. Children are started with an empty signal mask
// (child_process.cpp), so they receive the signals they are sent.
#include <atomic>
#include <functional>
#include <thread>

namespace bcisim::cli {

class InterruptWatcher {
 public:
  // Blocks SIGINT and SIGTERM in the calling (main) thread, so in every thread it starts later,
  // and starts the watcher. `on_signal(signo)` runs on the watcher thread for each signal.
  explicit InterruptWatcher(std::function<void(int)> on_signal);
  ~InterruptWatcher();  // stops the watcher and restores the signal mask
  InterruptWatcher(const InterruptWatcher&) = delete;
  InterruptWatcher& operator=(const InterruptWatcher&) = delete;

  // The first signal received, 0 if none.
  int received() const { return received_.load(); }

  static int exit_code(int signo) { return 128 + signo; }

 private:
  std::function<void(int)> on_signal_;
  std::atomic<int> received_{0};
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

// "SIGINT", "SIGTERM".
const char* signal_name(int signo);

}  // namespace bcisim::cli

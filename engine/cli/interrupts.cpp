#include "engine/cli/interrupts.hpp"

#include <pthread.h>
#include <signal.h>

namespace bcisim::cli {
namespace {

sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR2);  // only the destructor sends it, to wake the watcher
  return set;
}

}  // namespace

const char* signal_name(int signo) {
  switch (signo) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

InterruptWatcher::InterruptWatcher(std::function<void(int)> on_signal) : on_signal_(std::move(on_signal)) {
  const sigset_t set = interrupt_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  thread_ = std::thread([this] {
    const sigset_t waited = interrupt_signals();
    for (;;) {
      int signo = 0;
      if (sigwait(&waited, &signo) != 0) continue;
      if (stopping_.load()) return;
      if (signo == SIGUSR2) continue;
      int expected = 0;
      received_.compare_exchange_strong(expected, signo);
      on_signal_(signo);
    }
  });
}

InterruptWatcher::~InterruptWatcher() {
  stopping_.store(true);
  pthread_kill(thread_.native_handle(), SIGUSR2);
  thread_.join();
  const sigset_t set = interrupt_signals();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace bcisim::cli

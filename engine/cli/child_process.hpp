#pragma once
// Child processes of `bcisim sweep`: each sweep point is an ordinary `bcisim run` of this same
// executable, started with posix_spawn (so a crash or a failed run stays in its own process and
// the results cannot depend on how many run at once).
#include <sys/types.h>

#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace bcisim::cli {

// The running executable (/proc/self/exe resolved). Throws std::system_error.
std::filesystem::path current_executable();

// Starts argv[0] with arguments argv, stdin from /dev/null, stdout and stderr into log_file
// (created or truncated). The environment is inherited, plus BCISIM_PARENT_PID (the caller's pid,
// for die_with_parent()). Throws std::system_error.
pid_t spawn_logged(const std::vector<std::string>& argv, const std::filesystem::path& log_file);

inline constexpr std::string_view kParentPidVariable = "BCISIM_PARENT_PID";

// Called first thing in main(): a process started by spawn_logged() asks the kernel (Linux
// PR_SET_PDEATHSIG) for SIGTERM when its parent dies, so that a sweep or a regress killed with
// SIGKILL (which it cannot pass on) leaves no orphan run writing into its folder: the child
// stops and removes its staging folder as on any SIGTERM. Does nothing in a process that
// spawn_logged() did not start.
void die_with_parent();

struct ChildExit {
  pid_t pid = -1;
  bool exited = false;  // exit code is `code`; otherwise killed by `signal`
  int code = 0;
  int signal = 0;
};
// The running children of one command, for stopping them all when the command is interrupted
// (interrupts.hpp): spawn() and forget() on the main thread, stop_all() from the watcher thread.
class ChildGroup {
 public:
  // spawn_logged(), remembered; refused (std::system_error) once stop_all() was called.
  pid_t spawn(const std::vector<std::string>& argv, const std::filesystem::path& log_file);
  void forget(pid_t pid);  // after it was waited for
  // Sends `signo` to every running child and refuses to start more.
  void stop_all(int signo);
  bool stopping() const;

 private:
  mutable std::mutex mutex_;
  std::set<pid_t> running_;
  bool stopping_ = false;
};

// Waits for any child to end (retries when interrupted). Throws std::system_error (ECHILD: none left).
ChildExit wait_any_child();
// "exit code 3" or "killed by signal 9 (Killed)".
std::string describe(const ChildExit& exit);

// Why a child `bcisim run` failed, from how it ended and the log it wrote: the message it
// printed ("bcisim: run failed: <reason>"), "bad input: <message>" (exit 2), else how it
// ended and the last line it printed.
std::string run_failure_reason(const ChildExit& exit, const std::filesystem::path& log_file);

}  // namespace bcisim::cli

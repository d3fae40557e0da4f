#include "engine/cli/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <fstream>
#include <string_view>
#include <system_error>

#include "engine/cli/commands.hpp"

extern char** environ;

namespace bcisim::cli {
namespace {

// RAII around posix_spawn_file_actions_t.
class FileActions {
 public:
  FileActions() {
    if (const int rc = posix_spawn_file_actions_init(&actions_); rc != 0) throw std::system_error(rc, std::generic_category(), "posix_spawn_file_actions_init");
  }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;

  void open(int fd, const char* path, int flags, mode_t mode) { check(posix_spawn_file_actions_addopen(&actions_, fd, path, flags, mode)); }
  void dup2(int from, int to) { check(posix_spawn_file_actions_adddup2(&actions_, from, to)); }
  const posix_spawn_file_actions_t* get() const { return &actions_; }

 private:
  static void check(int rc) {
    if (rc != 0) throw std::system_error(rc, std::generic_category(), "posix_spawn_file_actions");
  }
  posix_spawn_file_actions_t actions_;
};

// RAII around posix_spawnattr_t: the child starts with no signal blocked and SIGINT, SIGTERM at
// their default action, whatever the parent blocks (interrupts.hpp blocks them in the parent).
class SpawnAttributes {
 public:
  SpawnAttributes() {
    if (const int rc = posix_spawnattr_init(&attr_); rc != 0) throw std::system_error(rc, std::generic_category(), "posix_spawnattr_init");
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    check(posix_spawnattr_setsigmask(&attr_, &none));
    check(posix_spawnattr_setsigdefault(&attr_, &defaults));
    check(posix_spawnattr_setflags(&attr_, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF));
  }
  ~SpawnAttributes() { posix_spawnattr_destroy(&attr_); }
  SpawnAttributes(const SpawnAttributes&) = delete;
  SpawnAttributes& operator=(const SpawnAttributes&) = delete;
  const posix_spawnattr_t* get() const { return &attr_; }

 private:
  static void check(int rc) {
    if (rc != 0) throw std::system_error(rc, std::generic_category(), "posix_spawnattr");
  }
  posix_spawnattr_t attr_;
};

}  // namespace

std::filesystem::path current_executable() { return std::filesystem::read_symlink("/proc/self/exe"); }

pid_t spawn_logged(const std::vector<std::string>& argv, const std::filesystem::path& log_file) {
  FileActions actions;
  actions.open(STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  // The path string must outlive posix_spawn (addopen keeps the pointer in glibc < 2.29).
  const std::string log = log_file.string();
  actions.open(STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  actions.dup2(STDOUT_FILENO, STDERR_FILENO);

  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // The environment, with the parent's pid for die_with_parent() (replacing any inherited one).
  const std::string parent_entry = std::string(kParentPidVariable) + "=" + std::to_string(::getpid());
  std::vector<char*> env;
  for (char** e = environ; *e != nullptr; ++e)
    if (std::string_view(*e).substr(0, kParentPidVariable.size() + 1) != parent_entry.substr(0, kParentPidVariable.size() + 1)) env.push_back(*e);
  env.push_back(const_cast<char*>(parent_entry.c_str()));
  env.push_back(nullptr);
  pid_t pid = -1;
  const SpawnAttributes attributes;
  if (const int rc = posix_spawn(&pid, args[0], actions.get(), attributes.get(), args.data(), env.data()); rc != 0) {
    throw std::system_error(rc, std::generic_category(), "cannot start " + argv[0]);
  }
  return pid;
}

void die_with_parent() {
  const char* value = std::getenv(std::string(kParentPidVariable).c_str());
  if (value == nullptr || *value == '\0') return;
  const pid_t parent = static_cast<pid_t>(std::strtol(value, nullptr, 10));
  // SIGTERM, not SIGKILL: the child then stops as it does when a scheduler stops it, removing
  // its staging folder (interrupts.hpp). The signal comes when the thread that spawned the child
  // ends; sweep and regress spawn from their main thread.
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) {  // the parent died before the request was made
    std::cerr << "bcisim: the command that started this run (pid " << parent << ") is gone; stopping\n";
    std::_Exit(128 + SIGTERM);
  }
}

ChildExit wait_any_child() {
  int status = 0;
  pid_t pid = -1;
  do {
    pid = waitpid(-1, &status, 0);
  } while (pid < 0 && errno == EINTR);
  if (pid < 0) throw std::system_error(errno, std::generic_category(), "waitpid");
  ChildExit exit;
  exit.pid = pid;
  exit.exited = WIFEXITED(status);
  exit.code = exit.exited ? WEXITSTATUS(status) : 0;
  exit.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return exit;
}

std::string describe(const ChildExit& exit) {
  if (exit.exited) return "exit code " + std::to_string(exit.code);
  return "killed by signal " + std::to_string(exit.signal) + " (" + strsignal(exit.signal) + ")";
}

std::string run_failure_reason(const ChildExit& exit, const std::filesystem::path& log_file) {
  std::ifstream in(log_file);
  std::string line, last, reason;
  constexpr std::string_view kRunFailed = "bcisim: run failed: ";
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.rfind(kRunFailed, 0) == 0) reason = line.substr(kRunFailed.size());
  }
  if (!reason.empty() && exit.exited && exit.code == kExitRunFailed) return reason;
  if (exit.exited && exit.code == kExitBadInput) return "bad input: " + last;
  return describe(exit) + (last.empty() ? std::string() : ": " + last);
}

}  // namespace bcisim::cli

namespace bcisim::cli {

pid_t ChildGroup::spawn(const std::vector<std::string>& argv, const std::filesystem::path& log_file) {
  const std::lock_guard lock(mutex_);
  if (stopping_) throw std::system_error(ECANCELED, std::generic_category(), "interrupted: not starting " + argv[0]);
  const pid_t pid = spawn_logged(argv, log_file);
  running_.insert(pid);
  return pid;
}

void ChildGroup::forget(pid_t pid) {
  const std::lock_guard lock(mutex_);
  running_.erase(pid);
}

void ChildGroup::stop_all(int signo) {
  const std::lock_guard lock(mutex_);
  stopping_ = true;
  for (const pid_t pid : running_) ::kill(pid, signo);
}

bool ChildGroup::stopping() const {
  const std::lock_guard lock(mutex_);
  return stopping_;
}

}  // namespace bcisim::cli

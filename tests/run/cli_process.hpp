#pragma once
// Runs the bcisim executable (BCISIM_CLI) from a test, as a user would from a shell: stdout
// through a pipe, stderr through a file, the exit code.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace bcisim::cli_test {

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` are shell words after the executable; `scratch` holds the stderr file while it runs;
// `cwd`, when given, is the folder the command runs in.
inline CliResult run_bcisim(const std::string& args, const std::filesystem::path& scratch, const std::filesystem::path& cwd = {}) {
  std::filesystem::create_directories(scratch);
  const std::filesystem::path err_file = std::filesystem::absolute(scratch) / ("stderr." + std::to_string(::getpid()));
  const std::string cd = cwd.empty() ? std::string() : "cd '" + cwd.string() + "' && ";
  const std::string cmd = cd + std::string(BCISIM_CLI) + " " + args + " 2>" + err_file.string();
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) r.out += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err_file);
  std::filesystem::remove(err_file);
  return r;
}

// Starts bcisim in the background (no shell): stdout and stderr into files. For tests that send
// it a signal. Returns the pid; wait_for() gives its exit code (128 + n when killed by signal n).
inline pid_t start_bcisim(const std::vector<std::string>& args, const std::filesystem::path& out_file, const std::filesystem::path& err_file) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* out = std::freopen(out_file.c_str(), "w", stdout);
    std::FILE* err = std::freopen(err_file.c_str(), "w", stderr);
    if (out == nullptr || err == nullptr) ::_exit(126);
    std::vector<char*> argv;
    std::string exe = BCISIM_CLI;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

inline int wait_for(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// Processes whose command line contains `text` (from /proc), e.g. the children of a sweep.
inline int processes_with(const std::string& text) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = slurp(e.path() / "cmdline");
    for (char& c : cmdline)
      if (c == '\0') c = ' ';
    if (cmdline.find(text) != std::string::npos) ++n;
  }
  return n;
}

}  // namespace bcisim::cli_test

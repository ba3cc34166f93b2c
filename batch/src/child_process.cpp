#include "batch/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "process/parent_watch.hpp"

extern char** environ;

namespace batch {
namespace {

constexpr double kGraceSeconds = 10.0;  // for a child to end after SIGTERM before it is killed

ExitStatus decode(int status) {
  if (WIFSIGNALED(status)) return {128 + WTERMSIG(status), WTERMSIG(status)};
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 1, 0};
}

// Owns the attribute objects of one posix_spawn call.
struct SpawnSettings {
  posix_spawn_file_actions_t actions{};
  posix_spawnattr_t attributes{};
  SpawnSettings() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
  }
  ~SpawnSettings() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
  SpawnSettings(const SpawnSettings&) = delete;
  SpawnSettings& operator=(const SpawnSettings&) = delete;
};

}  // namespace

std::string ExitStatus::to_string() const {
  if (signal != 0) return "signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit " + std::to_string(code);
}

ChildProcess ChildProcess::start(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                                 const std::map<std::string, std::string>& environment, const std::filesystem::path& log) {
  {
    std::ofstream header(log, std::ios::binary | std::ios::trunc);
    if (!header) throw std::runtime_error("cannot write " + log.string());
    header << "$ " << program.string();
    for (const std::string& a : arguments) header << ' ' << a;
    header << '\n';
  }
  std::vector<std::string> args{program.string()};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::map<std::string, std::string> set = environment;
  set[process::kParentPidVariable] = std::to_string(getpid());  // the child may stop with us (process::stop_with_parent)
  std::vector<std::string> variables;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string v(*e);
    if (!set.contains(v.substr(0, v.find('=')))) variables.push_back(v);
  }
  for (const auto& [name, value] : set) variables.push_back(name + "=" + value);
  std::vector<char*> argv, envp;
  for (std::string& a : args) argv.push_back(a.data());
  for (std::string& v : variables) envp.push_back(v.data());
  argv.push_back(nullptr), envp.push_back(nullptr);

  SpawnSettings s;
  posix_spawn_file_actions_addopen(&s.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&s.actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_APPEND, 0);
  posix_spawn_file_actions_adddup2(&s.actions, STDOUT_FILENO, STDERR_FILENO);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (const int sig : {SIGINT, SIGTERM, SIGCHLD, SIGPIPE}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigmask(&s.attributes, &none);
  posix_spawnattr_setsigdefault(&s.attributes, &defaults);
  posix_spawnattr_setflags(&s.attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  if (const int error = posix_spawn(&pid, program.c_str(), &s.actions, &s.attributes, argv.data(), envp.data()); error != 0)
    throw std::runtime_error("cannot start " + program.string() + ": " + std::strerror(error));
  return ChildProcess(pid);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)), status_(std::exchange(other.status_, std::nullopt)) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    if (running()) stop(kGraceSeconds);
    pid_ = std::exchange(other.pid_, -1);
    status_ = std::exchange(other.status_, std::nullopt);
  }
  return *this;
}

ChildProcess::~ChildProcess() {
  if (running()) stop(kGraceSeconds);
}

std::optional<ExitStatus> ChildProcess::poll() {
  if (pid_ <= 0 || status_) return status_;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == pid_) status_ = decode(status);
  else if (r < 0 && errno != EINTR) status_ = ExitStatus{1, 0};  // not our child any more: nothing to wait for
  return status_;
}

ExitStatus ChildProcess::wait() {
  while (pid_ > 0 && !status_) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, 0);
    if (r == pid_) status_ = decode(status);
    else if (r < 0 && errno != EINTR) status_ = ExitStatus{1, 0};
  }
  return status_.value_or(ExitStatus{});
}

void ChildProcess::terminate() {
  if (running()) ::kill(pid_, SIGTERM);
}

ExitStatus ChildProcess::stop(double grace_seconds) {
  terminate();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_seconds);
  while (!poll() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (running()) ::kill(pid_, SIGKILL);
  return wait();
}

std::string last_lines(const std::filesystem::path& log, std::size_t n, const std::string& indent) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) lines.push_back(line);
  }
  std::string s;
  for (std::size_t k = lines.size() > n ? lines.size() - n : 0; k < lines.size(); ++k) s += (s.empty() ? "" : "\n") + indent + lines[k];
  return s;
}

}  // namespace batch

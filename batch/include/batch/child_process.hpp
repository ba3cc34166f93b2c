#pragma once
// One child process (posix_spawn): a program with its arguments, this process's environment with
// some variables set, standard input from /dev/null, standard output and error into a log file.
// The child starts with no signal blocked and SIGINT, SIGTERM, SIGCHLD, SIGPIPE at their defaults,
// whatever the parent blocks; it stays in the parent's process group (a terminal's Ctrl-C reaches
// it too).
//
// Ownership: a ChildProcess owns its child: destroying one that still runs stops it (SIGTERM, then
// SIGKILL after 10 s), so that no child outlives its owner unreaped; the child's environment
// names its parent (process::kParentPidVariable), so that one that calls process::stop_with_parent
// stops when its owner is killed outright. Not copyable, movable.

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace batch {

/// How a child ended: its exit code, or the signal that ended it.
struct ExitStatus {
  int code = 0;
  int signal = 0;  ///< 0: it exited by itself

  [[nodiscard]] bool ok() const { return code == 0 && signal == 0; }
  /// "exit 2", "signal 9 (Killed)".
  [[nodiscard]] std::string to_string() const;
};

class ChildProcess {
 public:
  /// Starts `program` with `arguments` (argv[1...]); `environment` adds or replaces variables.
  /// The log gets the command line first, then the child's output. Throws std::runtime_error
  /// naming the program or the log when it cannot be started.
  static ChildProcess start(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                            const std::map<std::string, std::string>& environment, const std::filesystem::path& log);

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();

  /// Its status once it has ended (reaped then), nullopt while it runs. Never blocks.
  std::optional<ExitStatus> poll();
  /// Blocks until it has ended.
  ExitStatus wait();
  /// Sends SIGTERM (nothing when it has ended).
  void terminate();
  /// SIGTERM, then SIGKILL if it has not ended after `grace_seconds`; returns once it has ended.
  ExitStatus stop(double grace_seconds);
  [[nodiscard]] bool running() const { return pid_ > 0 && !status_; }

 private:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
};

/// The last `n` non-blank lines of a log, each after `indent`, joined by newlines.
[[nodiscard]] std::string last_lines(const std::filesystem::path& log, std::size_t n, const std::string& indent);

}  // namespace batch

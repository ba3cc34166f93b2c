#include "process/parent_watch.hpp"

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

namespace process {

void stop_with_parent() {
  const char* parent = std::getenv(kParentPidVariable);
  if (!parent) return;
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != static_cast<pid_t>(std::atoll(parent))) raise(SIGTERM);  // it died before the prctl
}

}  // namespace process

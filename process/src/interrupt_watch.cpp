#include "process/interrupt_watch.hpp"

#include <ctime>

#include <pthread.h>

namespace process {

InterruptWatch::InterruptWatch() {
  sigemptyset(&watched_);
  sigaddset(&watched_, SIGINT);
  sigaddset(&watched_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &watched_, &previous_);
}

int InterruptWatch::take() const {
  const timespec now{0, 0};
  const int signal = sigtimedwait(&watched_, nullptr, &now);
  return signal == SIGINT || signal == SIGTERM ? signal : 0;
}

void InterruptWatch::release() {
  // Unblocking delivers what is pending: the default action ends the process, as without us.
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

}  // namespace process

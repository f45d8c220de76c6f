// Ctrl-C and kill during a run: SIGINT and SIGTERM only set a flag (all a signal handler may
// safely do); the run loop sees it after the current step, writes its complete rows and a
// summary.json with status "interrupted", and the command exits 128 + the signal (130, 143).
#pragma once

#include <csignal>

namespace pushbelt {

class InterruptFlag {
 public:
  // Installs the handlers; the destructor puts the previous ones back.
  InterruptFlag();
  ~InterruptFlag();
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;

  // 0, or the number of the signal that arrived first.
  const volatile std::sig_atomic_t* flag() const;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

// Exit status of a command ended by `signal` (the shell's convention).
inline int interrupted_exit_status(int signal) { return 128 + signal; }

}  // namespace pushbelt

#include "sim/run/interrupt.hpp"

namespace pushbelt {
namespace {

volatile std::sig_atomic_t caught = 0;

// Async-signal-safe: one store to a sig_atomic_t. A second signal keeps the first number.
extern "C" void on_signal(int signal) {
  if (caught == 0) caught = signal;
}

}  // namespace

InterruptFlag::InterruptFlag() {
  caught = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a write in progress completes; the loop checks the flag each step
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

InterruptFlag::~InterruptFlag() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

const volatile std::sig_atomic_t* InterruptFlag::flag() const { return &caught; }

}  // namespace pushbelt

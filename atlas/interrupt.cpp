#include "atlas/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <string>

#include "atlas/diagnostics.hpp"

namespace np {
namespace {

volatile std::sig_atomic_t g_flag = 0;

extern "C" void on_signal(int sig) {
  g_flag = 1;
  std::signal(sig, SIG_DFL);
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() { return g_flag != 0; }
void throw_if_interrupted(const char* doing) {
  if (g_flag != 0) throw UserError(ExitCode::kInterrupted, std::string("interrupted while ") + doing);
}

void request_interrupt() { g_flag = 1; }
void clear_interrupt() { g_flag = 0; }

}  // namespace np

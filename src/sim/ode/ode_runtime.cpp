#include "sim/ode/ode_runtime.h"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace snakebot::sim::ode {
namespace {

[[noreturn]] void throw_failure(int num, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  throw OdeFailure("ODE error " + std::to_string(num) + ": " + text);
}

// ODE calls abort() when these handlers return; throwing unwinds out of the step instead, and the trial
// discards the world. ODE is C++ inside, so the exception passes through its frames.
void on_error(int num, const char* msg, va_list ap) { throw_failure(num, msg, ap); }
void on_debug(int num, const char* msg, va_list ap) { throw_failure(num, msg, ap); }
// Messages are warnings (e.g. "LCP internal error, s <= 0") that ODE recovers from; the trial's own
// checks catch the consequences, so they are not printed.
void on_message(int, const char*, va_list) {}

}  // namespace

void ensure_ode_ready() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(on_error);
    dSetDebugHandler(on_debug);
    dSetMessageHandler(on_message);
  });
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    thread_ready = true;
  }
}

}  // namespace snakebot::sim::ode

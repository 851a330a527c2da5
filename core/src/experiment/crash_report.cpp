#include "morphodev/experiment/crash_report.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

// Sanitizers report crashes themselves; their handlers stay.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MORPHODEV_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define MORPHODEV_SANITIZED 1
#endif
#endif

namespace morphodev {

namespace {

char g_message[2048];
std::size_t g_length = 0;
[[maybe_unused]] char g_alternate_stack[64 * 1024];  // the handler also runs after a stack overflow

extern "C" void on_crash(int signal) {
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, g_message, g_length);
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

}  // namespace

void install_crash_report(const std::string& message) {
#ifdef MORPHODEV_SANITIZED
  (void)message;
#else
  g_length = std::min(message.size(), sizeof(g_message));
  std::memcpy(g_message, message.data(), g_length);
  stack_t stack = {};
  stack.ss_sp = g_alternate_stack;
  stack.ss_size = sizeof(g_alternate_stack);
  ::sigaltstack(&stack, nullptr);
  struct sigaction action = {};
  action.sa_handler = on_crash;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_ONSTACK | SA_RESETHAND;
  for (int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::sigaction(signal, &action, nullptr);
#endif
}

}  // namespace morphodev

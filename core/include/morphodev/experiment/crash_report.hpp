#pragma once

/// @file
/// A last message when the process crashes (a plugin that segfaults): what is saved and how to
/// resume. The crash then proceeds as it would have (core dump, exit by the signal).

#include <string>

namespace morphodev {

/// Prints `message` on stderr if the process receives SIGSEGV, SIGBUS, SIGFPE or SIGILL, then
/// lets the signal end it. Builds with a sanitizer keep the sanitizer's own report instead.
void install_crash_report(const std::string& message);

}  // namespace morphodev

#pragma once

/// @file
/// Stopping a run cleanly on SIGINT or SIGTERM: the runner finishes the generation it is
/// writing, stops before the next one, and leaves its checkpoint to be resumed.

namespace morphodev {

/// Installs handlers for SIGINT and SIGTERM that request a stop. A second signal of either
/// kind ends the process at once (the files stay whole: every write is atomic).
void install_stop_handlers();

/// Requests a stop as if the signal had arrived (signal 0 for a stop requested by code).
void request_stop(int signal);

/// Whether a stop was requested.
bool stop_requested();

/// The signal that requested the stop, 0 when none (or requested by code).
int stop_signal();

/// Clears a stop request (for tests).
void clear_stop_request();

}  // namespace morphodev

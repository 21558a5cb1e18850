#pragma once
// Ctrl-C and SIGTERM ask a running job to stop at the next step boundary, so that it writes
// what it has (probes, run.json) and exits cleanly instead of being killed mid-write.
namespace strand {

/// Installs SIGINT and SIGTERM handlers that set the stop request (idempotent).
void install_interrupt_handlers();
/// True once a stop was requested.
bool interrupt_requested();
/// Sets or clears the request (tests). A third Ctrl-C still ends the process at once.
void request_interrupt(bool value = true);

}  // namespace strand

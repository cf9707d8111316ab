// SIGINT and SIGTERM as a flag a main loop polls: the process then stops cleanly (exit code 0).
#pragma once

namespace roadcast::runtime {

// Installs the handlers (idempotent). After it, the signals set the flag instead of killing.
void install_stop_signal_handlers();
bool stop_requested();

}  // namespace roadcast::runtime

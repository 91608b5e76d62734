#pragma once
/// \file interrupt.hpp
/// SIGINT/SIGTERM as a flag that long work polls between steps, so a bake can write a checkpoint
/// and exit 130 instead of dying mid-write.

namespace np {

/// Installs handlers for SIGINT and SIGTERM that set the flag (a second signal restores the
/// default action, so a stuck process can still be stopped).
void install_interrupt_handlers();
/// True once SIGINT or SIGTERM arrived (or `request_interrupt` was called).
bool interrupt_requested();
/// Throws np::UserError (exit 130) "interrupted while `doing`" once the flag is set: the check a
/// phase with nothing to save (parsing, loading) makes between its steps.
void throw_if_interrupted(const char* doing);
/// Sets the flag by hand (tests; a kill after N steps).
void request_interrupt();
/// Clears the flag (tests).
void clear_interrupt();

}  // namespace np

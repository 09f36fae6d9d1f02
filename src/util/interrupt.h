#pragma once
// SIGINT and SIGTERM during a long run (generate, train, reproduce): every
// temporary that an AtomicFile still holds is unlinked, a message goes to
// stderr and the process exits with 128 + the signal (130, 143). A final name
// is only ever produced by rename(2) of a complete temporary, so an
// interrupted run leaves complete files or none, never a half-written one.
//
// The handler does only async-signal-safe work (atomic loads, unlink, write,
// _exit): the run is stopped where it stands instead of unwinding it, because
// the loops it interrupts (OpenMP regions, HDF5 writes, optimizers) have no
// cancellation points. The temporaries sit in a fixed table of slots, so the
// handler never reads memory that another thread may be freeing.
#include <filesystem>

namespace grasptune {

// Installs the handlers for SIGINT and SIGTERM (idempotent). A second signal
// while the first is handled kills the process the default way.
void InstallInterruptHandlers();

// The table of temporaries the handler removes. Register returns a slot, or
// -1 when the path is too long or every slot is taken (the file is then not
// removed on a signal, only by its owner). Unregister(-1) does nothing.
int RegisterTemporary(const std::filesystem::path& path);
void UnregisterTemporary(int slot);

// Exit status of a run stopped by `signal`: 128 + signal.
constexpr int InterruptExitStatus(int signal) { return 128 + signal; }

}  // namespace grasptune

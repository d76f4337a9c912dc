// What SIGINT, SIGTERM and SIGHUP clean up before the process dies: the
// temporary files of outputs not yet committed (image/atomic_file.h) and the
// child processes regress started (regress/runner.cpp). Registries of fixed
// size, so that the handler needs only async-signal-safe calls (unlink, kill,
// waitpid, nanosleep) and no allocation or lock.
#pragma once

#include <sys/types.h>

#include <string>

namespace vkphong::interrupts {

// Installs the handler for SIGINT, SIGTERM and SIGHUP (once; main calls it).
// The handler removes every registered temporary, sends SIGTERM to every
// registered child's process group, waits up to 2 s for them, SIGKILLs the
// rest and reaps them, then re-raises the signal with its default action (so
// the exit status says which signal ended the process). Also ignores SIGXFSZ
// and SIGPIPE (a closed pipe is then a write error, one line, temporaries
// removed, instead of a silent death).
void install();

// Registers a temporary file to remove on a signal; returns its slot, or -1
// when the registry (256 slots) is full or the path longer than PATH_MAX
// (then it is not removed on a signal, only by its owner).
int add_temporary(const std::string& path);
// Forgets slot `slot` (-1: nothing); call before renaming or removing the file.
void remove_temporary(int slot);

// Registers a child that leads its own process group (posix_spawn with
// POSIX_SPAWN_SETPGROUP 0); returns its slot or -1 (registry full).
int add_child(pid_t pid);
void remove_child(int slot);

// A stretch that a signal must not cut in two (renaming a run's outputs into
// place, or rolling them back): SIGINT, SIGTERM and SIGHUP arriving meanwhile
// are held, and the first is acted on when the outermost Hold ends. Nests.
class Hold {
 public:
  Hold();
  ~Hold();
  Hold(const Hold&) = delete;
  Hold& operator=(const Hold&) = delete;
};

// Brackets the creation of something the handler must clean up (a temporary
// file, a child) up to its registration: the handler waits for every thread
// inside one (regress's workers) before its last sweep, and once a signal has
// arrived a new one throws Error(Io) "interrupted" instead of starting, so
// nothing is created after the sweep that would outlive the process.
class Creating {
 public:
  Creating();
  ~Creating();
  Creating(const Creating&) = delete;
  Creating& operator=(const Creating&) = delete;
};

// The handler's child clean-up, also for a timed-out case: SIGTERM to the
// group, up to `grace_ms` for the child to exit, then SIGKILL; reaps it.
// Returns the child's wait status.
int terminate_child(pid_t pid, int grace_ms);

}  // namespace vkphong::interrupts

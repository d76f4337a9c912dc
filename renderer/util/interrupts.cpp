#include "util/interrupts.h"

#include <limits.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <ctime>

#include "util/error.h"

namespace vkphong::interrupts {
namespace {

constexpr int kSlots = 256;

// state: 0 free, 1 being filled, 2 live (the handler removes only live ones).
struct TempSlot {
  std::atomic<int> state{0};
  char path[PATH_MAX];
};
TempSlot g_temps[kSlots];
std::atomic<pid_t> g_children[kSlots];
std::atomic<int> g_holds{0};    // open Hold scopes
std::atomic<int> g_held{0};     // the first signal that arrived during one
std::atomic<bool> g_stopping{false};  // a signal is being handled: create nothing new
std::atomic<int> g_creating{0};       // threads inside a Creating scope
thread_local int t_creating = 0;      // this thread's share of it

// One pass: every live temporary removed, every registered child's group
// sent SIGTERM, then waited for (SIGKILL after 2 s) and reaped.
void sweep() {
  for (TempSlot& s : g_temps)
    if (s.state.load() == 2) {
      unlink(s.path);
      s.state.store(0);
    }
  for (auto& c : g_children)
    if (const pid_t pid = c.load(); pid > 0) kill(-pid, SIGTERM);
  for (auto& c : g_children)
    if (const pid_t pid = c.exchange(0); pid > 0) terminate_child(pid, 2000);
}

void sleep_ms(long ms) {
  timespec t{ms / 1000, (ms % 1000) * 1000000L};
  while (nanosleep(&t, &t) != 0 && errno == EINTR) {
  }
}

void on_signal(int sig) {
  if (g_holds.load() > 0) {
    int none = 0;
    g_held.compare_exchange_strong(none, sig);
    return;
  }
  const int saved = errno;
  g_stopping.store(true);
  // Other threads may be between creating a file or a child and registering
  // it: sweep until none is (at most ~5 s), then once more.
  sweep();
  for (int waited = 0; g_creating.load() - t_creating > 0 && waited < 5000; waited += 10) {
    sleep_ms(10);
    sweep();
  }
  sweep();
  errno = saved;
  signal(sig, SIG_DFL);
  raise(sig);
}

}  // namespace

void install() {
  static bool done = false;
  if (done) return;
  done = true;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  // One handler at a time: a second signal waits until the first has cleaned up.
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, s);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    sigaction(s, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // nohup and friends: stay ignored
    sigaction(s, &sa, nullptr);
  }
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, which is one
  // error line and no output, instead of a core dump.
  signal(SIGXFSZ, SIG_IGN);
  signal(SIGPIPE, SIG_IGN);
}

Creating::Creating() {
  g_creating.fetch_add(1);
  ++t_creating;
  if (g_stopping.load()) {
    --t_creating;
    g_creating.fetch_sub(1);
    throw Error(ErrorKind::Io, "interrupted");
  }
}

Creating::~Creating() {
  --t_creating;
  g_creating.fetch_sub(1);
}

Hold::Hold() { g_holds.fetch_add(1); }

Hold::~Hold() {
  if (g_holds.fetch_sub(1) != 1) return;
  if (const int sig = g_held.exchange(0)) raise(sig);
}

int add_temporary(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!g_temps[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_temps[i].path, path.c_str(), path.size() + 1);
    g_temps[i].state.store(2);
    return i;
  }
  return -1;
}

void remove_temporary(int slot) {
  if (slot >= 0 && slot < kSlots) g_temps[slot].state.store(0);
}

int add_child(pid_t pid) {
  for (int i = 0; i < kSlots; ++i) {
    pid_t expected = 0;
    if (g_children[i].compare_exchange_strong(expected, pid)) return i;
  }
  return -1;
}

void remove_child(int slot) {
  if (slot >= 0 && slot < kSlots) g_children[slot].store(0);
}

int terminate_child(pid_t pid, int grace_ms) {
  int status = 0;
  kill(-pid, SIGTERM);
  for (int waited = 0; waited < grace_ms; waited += 10) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno != EINTR)) return status;
    sleep_ms(10);
  }
  kill(-pid, SIGKILL);
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace vkphong::interrupts

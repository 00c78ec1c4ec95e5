#include "cli/interrupt_signal.h"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>

namespace platebif {
namespace {

// Lock-free, hence async-signal-safe to store from a handler (C++17 [support.signal]).
std::atomic<int> g_received_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the interrupt flag must be lock-free");
// Nested InterruptSignals: the outermost installs the handlers and restores
// the previous ones. Commands run side by side on a sweep's threads nest
// theirs inside the sweep's, so the count is guarded.
std::mutex g_install_mutex;
std::atomic<int> g_depth{0};
struct sigaction g_previous_int, g_previous_term;

extern "C" void OnInterruptSignal(int signal_number) {
  int expected = 0;
  if (!g_received_signal.compare_exchange_strong(expected, signal_number)) {
    // The second request: stop waiting for a safe point.
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
}

}  // namespace

InterruptSignal::InterruptSignal() {
  const std::lock_guard<std::mutex> lock(g_install_mutex);
  if (g_depth++ > 0) return;
  g_received_signal.store(0);
  struct sigaction action = {};
  action.sa_handler = OnInterruptSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a read or write under way (writing the diagram) is resumed, not failed with EINTR.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptSignal::~InterruptSignal() {
  const std::lock_guard<std::mutex> lock(g_install_mutex);
  if (--g_depth > 0) return;
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

bool InterruptSignal::Pending() { return g_depth > 0 && g_received_signal.load(std::memory_order_relaxed) != 0; }

const char* InterruptSignal::PendingName() {
  switch (g_received_signal.load(std::memory_order_relaxed)) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "no signal";
  }
}

void InterruptSignal::SignalHereIfTesting(const char* phase) {
  const char* wanted = std::getenv("PLATEBIF_TEST_SIGNAL_IN");
  if (wanted != nullptr && std::strcmp(wanted, phase) == 0) std::raise(SIGTERM);
}

void InterruptSignal::SignalAtCallIfTesting(const char* phase, int call) {
  const char* wanted = std::getenv("PLATEBIF_TEST_SIGNAL_IN");
  if (wanted == nullptr) return;
  const std::size_t length = std::strlen(phase);
  if (std::strncmp(wanted, phase, length) != 0) return;
  // "phase" is "phase:1".
  const bool hit = wanted[length] == '\0' ? call == 1 : wanted[length] == ':' && std::atoi(wanted + length + 1) == call;
  if (hit) std::raise(SIGTERM);
}

bool InterruptSignal::Requested() const { return g_received_signal.load(std::memory_order_relaxed) != 0; }

int InterruptSignal::Signal() const { return g_received_signal.load(std::memory_order_relaxed); }

const char* InterruptSignal::SignalName() const { return PendingName(); }

std::function<bool()> InterruptSignal::Poll() const { return PendingPoll(); }

std::function<bool()> InterruptSignal::PendingPoll() { return PendingPollIn("poll"); }

std::function<bool()> InterruptSignal::PendingPollIn(const char* phase) {
  // The seam's "phase:K" signals at this poll's K-th call (its copies share the count).
  auto calls = std::make_shared<int>(0);
  return [phase, calls] {
    // Once: a second SIGTERM would end the process by the default action.
    if (!Pending()) SignalAtCallIfTesting(phase, ++*calls);
    return Pending();
  };
}

}  // namespace platebif

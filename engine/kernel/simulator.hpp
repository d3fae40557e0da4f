#pragma once
// The discrete-event simulator (DESIGN.md, "The kernel").
//
// Events are ordered by the key (time, phase, seq). seq is a global insertion counter, so events
// with equal time and phase run first-in first-out whatever the heap does internally. A periodic
// event's n-th occurrence is at offset + n * period, computed from n (never accumulated), and it is
// re-inserted with a fresh seq after it runs, which keeps ties among periodic events in a stable
// order. Cancelling only sets a flag; the heap entry is discarded when it reaches the top.
//
// Single-threaded by design: determinism is a contract, and a discrete-event run has one clock.
#include <cstdint>
#include <functional>
#include <vector>

#include "engine/kernel/phase.hpp"
#include "engine/kernel/time.hpp"

namespace bcisim::kernel {

// Handle of a scheduled event: a unique id (0 is never valid) and the slot that holds it, so that
// cancel() is O(1) and a stale handle to a reused slot is recognised by its id.
struct EventId {
  std::uint64_t value = 0;
  std::uint32_t slot = 0;
  constexpr bool operator==(const EventId&) const = default;
};

class Simulator {
 public:
  using Action = std::function<void()>;

  Simulator() = default;
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Runs `action` once at `at` (>= now()) in `phase`. Throws std::logic_error for a time in the past.
  EventId schedule(Time at, Phase phase, Action action);
  // Runs `action` at offset + n * period for n = 0, 1, 2, ... (offset >= now(), period > 0).
  EventId schedule_every(Time period, Time offset, Phase phase, Action action);
  // Cancels a pending event (one-shot or periodic; a periodic event may cancel itself while it
  // runs). Returns false if the id is unknown, already ran (one-shot) or was already cancelled.
  bool cancel(EventId id);

  // Executes, in key order, every event with time <= t_end, then sets now() to t_end.
  // If an action calls stop(), returns right after that action with now() at its time.
  void run_until(Time t_end);
  void stop() { stop_requested_ = true; }
  bool stopped() const { return stopped_; }

  Time now() const { return now_; }
  // Phase of the event being executed (meaningful inside an action).
  Phase current_phase() const { return current_phase_; }
  std::uint64_t events_executed() const { return executed_; }
  std::size_t pending() const { return heap_.size(); }

 private:
  struct Key {
    Time time;
    Phase phase;
    std::uint64_t seq;
    std::uint32_t slot;
  };
  struct Slot {
    Action action;
    Time period;
    Time offset;
    std::int64_t occurrence = 0;  // n of the next occurrence (periodic)
    std::uint64_t id = 0;         // id of the event that owns the slot (0 when free)
    Phase phase = Phase::physics;
    bool periodic = false;
    bool cancelled = false;
  };
  static bool later(const Key& a, const Key& b);  // heap comparator: true if a runs after b

  EventId insert(Time at, Phase phase, Slot slot);
  void push_key(Time at, Phase phase, std::uint32_t slot);
  void release(std::uint32_t slot);
  Slot* find(EventId id);

  std::vector<Key> heap_;
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_slots_;
  Time now_{};
  Phase current_phase_ = Phase::physics;
  std::uint64_t next_seq_ = 0;
  std::uint64_t next_id_ = 1;
  std::uint64_t executed_ = 0;
  bool stop_requested_ = false;
  bool stopped_ = false;
};

}  // namespace bcisim::kernel

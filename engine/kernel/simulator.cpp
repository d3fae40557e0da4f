#include "engine/kernel/simulator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace bcisim::kernel {

bool Simulator::later(const Key& a, const Key& b) {
  if (a.time != b.time) return a.time > b.time;
  if (a.phase != b.phase) return a.phase > b.phase;
  return a.seq > b.seq;
}

void Simulator::push_key(Time at, Phase phase, std::uint32_t slot) {
  heap_.push_back(Key{at, phase, next_seq_++, slot});
  std::push_heap(heap_.begin(), heap_.end(), later);
}

EventId Simulator::insert(Time at, Phase phase, Slot slot) {
  if (at < now_) {
    throw std::logic_error("event scheduled in the past: at " + std::to_string(at.ns()) + " ns, now " +
                           std::to_string(now_.ns()) + " ns");
  }
  slot.id = next_id_++;
  slot.phase = phase;
  std::uint32_t index;
  if (!free_slots_.empty()) {
    index = free_slots_.back();
    free_slots_.pop_back();
    slots_[index] = std::move(slot);
  } else {
    index = static_cast<std::uint32_t>(slots_.size());
    slots_.push_back(std::move(slot));
  }
  push_key(at, phase, index);
  return EventId{slots_[index].id, index};
}

EventId Simulator::schedule(Time at, Phase phase, Action action) {
  Slot s;
  s.action = std::move(action);
  return insert(at, phase, std::move(s));
}

EventId Simulator::schedule_every(Time period, Time offset, Phase phase, Action action) {
  if (period <= Time{}) throw std::logic_error("schedule_every: period must be > 0");
  Slot s;
  s.action = std::move(action);
  s.period = period;
  s.offset = offset;
  s.periodic = true;
  return insert(offset, phase, std::move(s));
}

Simulator::Slot* Simulator::find(EventId id) {
  if (id.value == 0 || id.slot >= slots_.size()) return nullptr;
  Slot& s = slots_[id.slot];
  return s.id == id.value ? &s : nullptr;
}

bool Simulator::cancel(EventId id) {
  Slot* s = find(id);
  if (s == nullptr || s->cancelled) return false;
  s->cancelled = true;
  return true;
}

void Simulator::release(std::uint32_t slot) {
  slots_[slot].action = nullptr;
  slots_[slot].id = 0;
  free_slots_.push_back(slot);
}

void Simulator::run_until(Time t_end) {
  stop_requested_ = false;
  stopped_ = false;
  while (!heap_.empty() && heap_.front().time <= t_end) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const Key key = heap_.back();
    heap_.pop_back();
    Slot& slot = slots_[key.slot];
    if (slot.cancelled) {
      release(key.slot);
      continue;
    }
    now_ = key.time;
    current_phase_ = key.phase;
    ++executed_;
    // The action may schedule events, which may grow (reallocate) slots_: run a moved-out copy
    // of the function object and put it back afterwards.
    Action action = std::move(slot.action);
    action();
    Slot& after = slots_[key.slot];  // slots_ may have been reallocated
    if (after.periodic && !after.cancelled) {
      after.action = std::move(action);
      ++after.occurrence;
      push_key(periodic_time(after.offset, after.period, after.occurrence), after.phase, key.slot);
    } else {
      release(key.slot);
    }
    if (stop_requested_) {
      stopped_ = true;
      return;
    }
  }
  now_ = std::max(now_, t_end);
}

}  // namespace bcisim::kernel

#pragma once
// A request to stop a run early (the program's SIGINT and SIGTERM handlers
// make it): the driven run stops at the end of the step under way, writes a
// rolling checkpoint there and its run.json with stop reason "signal", and
// leaves its outputs as .partial files, so that `granref resume` goes on
// bitwise where it stopped. Async-signal-safe: one lock-free atomic flag.
#include <atomic>

namespace granref {

inline std::atomic<bool>& stop_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}
inline void request_stop() { stop_flag().store(true, std::memory_order_relaxed); }
inline bool stop_requested() { return stop_flag().load(std::memory_order_relaxed); }

}  // namespace granref

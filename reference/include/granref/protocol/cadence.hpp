#pragma once
// The one step cadence of the protocol layer: the driven run, the replica,
// the preparation under p, the toy model, a collision and the validate
// cases all loop through it. A loop is: stop? else count the step, advance
// it, then run the tasks in the order they were added, each-step tasks and
// periodic ones (at the multiples of their interval, in steps counted from
// the loop's origin) alike. A loop adds its output tasks before its
// checkpoint task, so that a checkpoint holds every output up to its step
// and a loop resumed from it goes on with the next step as the uninterrupted
// one does.
//
// Exceptions of the step or of a task (the instability guard's) leave the
// loop; the step count then includes the step that threw.
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace granref {

class Cadence {
 public:
  using Task = std::function<void(long long k)>;  // k: the step just done

  explicit Cadence(double dt) : dt_(dt) {}
  double dt() const { return dt_; }
  // An interval of time in steps: max(1, round(time / dt)).
  long long steps_of(double time) const { return std::max<long long>(1, std::llround(time / dt_)); }
  // The same, or 0 (never) for time <= 0.
  long long steps_or_never(double time) const { return time > 0.0 ? steps_of(time) : 0; }

  Cadence& each_step(Task task) { return every(1, std::move(task)); }
  // task(k) after every step k with k % n == 0; n <= 0: never (not added).
  Cadence& every(long long n, Task task) {
    if (n > 0) tasks_.push_back({n, std::move(task)});
    return *this;
  }

  // While k < k_end and not stop(): ++k, step(), the tasks. k is the
  // caller's step count, so that a checkpoint can hold it. Returns the number
  // of steps done.
  long long run(long long& k, long long k_end, const std::function<void()>& step,
                const std::function<bool()>& stop = {}) const {
    const long long k0 = k;
    while (k < k_end && !(stop && stop())) {
      ++k;
      step();
      for (const auto& t : tasks_)
        if (k % t.every == 0) t.run(k);
    }
    return k - k0;
  }

 private:
  struct Periodic {
    long long every;
    Task run;
  };
  double dt_;
  std::vector<Periodic> tasks_;
};

}  // namespace granref

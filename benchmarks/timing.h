// Wall-clock timing for the benchmarks (monotonic clock, seconds).
#pragma once

#include <algorithm>
#include <chrono>

namespace bench {

inline double wall_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

// Seconds taken by one call of f().
template <class F>
double time_once(F&& f) {
  const double t0 = wall_seconds();
  f();
  return wall_seconds() - t0;
}

struct StepTiming {
  long steps;      // per timed repeat
  double seconds;  // fastest repeat
};

// Times step(n): warms up until `warmup` seconds have passed, sizes one
// repeat to last about `target` seconds, and keeps the fastest of `repeats`.
// Step counts are even: the AA pattern alternates two kinds of step, and
// both must be in every measurement.
template <class Step>
StepTiming time_steps(Step&& step, double warmup, double target, int repeats, long min_steps) {
  long warm_steps = 0;
  const double t0 = wall_seconds();
  do {
    step(2);
    warm_steps += 2;
  } while (wall_seconds() - t0 < warmup);
  const double per_step = (wall_seconds() - t0) / double(warm_steps);
  long steps = 2 * std::max(1L, long(target / per_step / 2.0 + 0.5));
  steps = std::max(steps, min_steps + min_steps % 2);
  double best = 1e300;
  for (int r = 0; r < std::max(repeats, 1); ++r)
    best = std::min(best, time_once([&] { step(steps); }));
  return {steps, best};
}

}  // namespace bench

// Numbers for the progress line of fix lb/mbb: the largest fluid speed on the
// lattice and the update rate of the fluid kernel.
#pragma once

#include <chrono>
#include <string>

#include "lbm/lattice.h"

namespace lbdem {

// A wall-clock duration as a progress line shows it: "42.1s", "12m05s",
// "3h07m" (seconds, minutes and hours, whichever reads best).
std::string clock_text(double seconds);

// Largest |u| over the fluid cells, lattice units (solid cells report u = 0).
double max_lattice_speed(const lbm::Lattice& lattice);

// Million lattice (fluid cell) updates per second of the timed sections only,
// so the figure is the fluid kernel's, not LIGGGHTS' or the output's.
class ThroughputMeter {
 public:
  void start() { started_ = Clock::now(); }
  void stop(long cell_updates) {
    seconds_ += std::chrono::duration<double>(Clock::now() - started_).count();
    updates_ += double(cell_updates);
  }
  double mlups() const { return seconds_ > 0.0 ? updates_ / seconds_ * 1e-6 : 0.0; }
  double seconds() const { return seconds_; }
  void reset() { seconds_ = updates_ = 0.0; }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point started_{};
  double seconds_ = 0.0;
  double updates_ = 0.0;
};

}  // namespace lbdem

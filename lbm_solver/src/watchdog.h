// Error reporting for the stability watchdog and for out-of-range cells.
#pragma once

namespace lbm::detail {

// kind: 1 = not finite, 2 = non-positive density, 3 = Mach number above limit.
[[noreturn]] void throw_stability_error(long step, int x, int y, int z, int kind, double value,
                                        double mach_limit);
[[noreturn]] void throw_outside(const char* what, int x, int y, int z, int nx, int ny, int nz);

}  // namespace lbm::detail

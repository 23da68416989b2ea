// Memory bandwidth of this machine, measured in the same run as the lattice
// kernels, on arrays far larger than the last-level cache.
//
// Kernels (double precision, 64-byte aligned, static split over threads):
//   copy, ordinary stores   b[i] = a[i]   (STREAM copy)
//   copy, streaming stores  b[i] = a[i]   with non-temporal stores, which
//                                         skip the read-for-ownership
//   in-place update         a[i] = s a[i] (likwid-bench "update"): every
//                                         written line was just read, the
//                                         traffic pattern of the AA kernel
// Bytes are counted as STREAM does: 2 x 8 bytes per element (one read, one
// write), not counting the write-allocate read that ordinary stores into b
// cause; so ordinary-store copy moves 24 bytes per element on the bus but is
// credited with 16.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <map>
#include <vector>

namespace bench {

enum class StreamKernel { CopyOrdinary, CopyStreaming, UpdateInPlace };
const char* to_string(StreamKernel k);

// The instruction used for the streaming stores (or a note that the build
// has none and ordinary stores are used).
const char* streaming_store_instruction();

class StreamBandwidth {
 public:
  // Allocates and first-touches two arrays of array_bytes each.
  explicit StreamBandwidth(std::size_t array_bytes);
  ~StreamBandwidth();
  StreamBandwidth(const StreamBandwidth&) = delete;
  StreamBandwidth& operator=(const StreamBandwidth&) = delete;

  // Best of `repeats` runs, bytes per second, STREAM byte counting.
  double measure(StreamKernel kernel, int threads, int repeats);
  std::size_t array_bytes() const { return n_ * sizeof(double); }

 private:
  std::size_t n_;
  double* a_;
  double* b_;
};

// Bandwidth of each kernel (bytes/s) for each thread count.
struct StreamFigures {
  std::size_t array_bytes = 0;
  std::map<int, std::map<StreamKernel, double>> by_threads;
  double at(int threads, StreamKernel k) const { return by_threads.at(threads).at(k); }
};

// Measures every kernel for every thread count and prints a short report
// (array size, byte counting, instruction used, GB/s) to `out`.
StreamFigures measure_stream_figures(std::size_t array_bytes, const std::vector<int>& threads,
                                     int repeats, std::ostream& out);

}  // namespace bench

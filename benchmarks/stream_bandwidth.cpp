#include "stream_bandwidth.h"

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <new>
#include <ostream>

#include "timing.h"

#if defined(__AVX512F__) || defined(__AVX__) || defined(__SSE2__)
#include <immintrin.h>
#endif

#ifdef _OPENMP
#include <omp.h>
#endif

namespace bench {

const char* to_string(StreamKernel k) {
  switch (k) {
    case StreamKernel::CopyOrdinary: return "copy, ordinary stores";
    case StreamKernel::CopyStreaming: return "copy, streaming stores";
    default: return "in-place update";
  }
}

// Explicit vector loads and stores: a plain loop could be turned into a call
// to memcpy, which itself switches to non-temporal stores on large arrays
// and would blur the distinction this benchmark draws.
#if defined(__AVX512F__)
constexpr std::size_t kLanes = 8;
const char* streaming_store_instruction() { return "_mm512_stream_pd (AVX-512)"; }
static inline void copy_block(const double* a, double* b) { _mm512_store_pd(b, _mm512_load_pd(a)); }
static inline void stream_block(const double* a, double* b) { _mm512_stream_pd(b, _mm512_load_pd(a)); }
static inline void update_block(double* a, double s) {
  _mm512_store_pd(a, _mm512_mul_pd(_mm512_load_pd(a), _mm512_set1_pd(s)));
}
static inline void store_fence() { _mm_sfence(); }
#elif defined(__AVX__)
constexpr std::size_t kLanes = 4;
const char* streaming_store_instruction() { return "_mm256_stream_pd (AVX)"; }
static inline void copy_block(const double* a, double* b) { _mm256_store_pd(b, _mm256_load_pd(a)); }
static inline void stream_block(const double* a, double* b) { _mm256_stream_pd(b, _mm256_load_pd(a)); }
static inline void update_block(double* a, double s) {
  _mm256_store_pd(a, _mm256_mul_pd(_mm256_load_pd(a), _mm256_set1_pd(s)));
}
static inline void store_fence() { _mm_sfence(); }
#elif defined(__SSE2__)
constexpr std::size_t kLanes = 2;
const char* streaming_store_instruction() { return "_mm_stream_pd (SSE2)"; }
static inline void copy_block(const double* a, double* b) { _mm_store_pd(b, _mm_load_pd(a)); }
static inline void stream_block(const double* a, double* b) { _mm_stream_pd(b, _mm_load_pd(a)); }
static inline void update_block(double* a, double s) {
  _mm_store_pd(a, _mm_mul_pd(_mm_load_pd(a), _mm_set1_pd(s)));
}
static inline void store_fence() { _mm_sfence(); }
#else
constexpr std::size_t kLanes = 1;
const char* streaming_store_instruction() {
  return "none in this build: the streaming-store figures use ordinary stores";
}
static inline void copy_block(const double* a, double* b) { *b = *a; }
static inline void stream_block(const double* a, double* b) { *b = *a; }
static inline void update_block(double* a, double s) { *a *= s; }
static inline void store_fence() {}
#endif

// Cache lines are whole 64-byte blocks, so each thread's share starts on a
// line boundary.
constexpr std::size_t kLineDoubles = 8;

StreamBandwidth::StreamBandwidth(std::size_t array_bytes)
    : n_(std::max<std::size_t>(array_bytes / sizeof(double) / kLineDoubles, 1) * kLineDoubles) {
  a_ = static_cast<double*>(std::aligned_alloc(64, n_ * sizeof(double)));
  b_ = static_cast<double*>(std::aligned_alloc(64, n_ * sizeof(double)));
  if (!a_ || !b_) {
    std::free(a_);
    std::free(b_);
    throw std::bad_alloc();
  }
  double* a = a_;
  double* b = b_;
  const std::ptrdiff_t n = std::ptrdiff_t(n_);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    a[i] = 1.0;
    b[i] = 0.0;
  }
}

StreamBandwidth::~StreamBandwidth() {
  std::free(a_);
  std::free(b_);
}

double StreamBandwidth::measure(StreamKernel kernel, int threads, int repeats) {
  const std::size_t lines = n_ / kLineDoubles;
  double* a = a_;
  double* b = b_;
  // The update scale alternates so the values stay 1.0 and never denormalise.
  double scale = 2.0;
  double best = 1e300;
  for (int r = 0; r < std::max(repeats, 1); ++r) {
    const double s = scale;
    const double seconds = time_once([&] {
#pragma omp parallel num_threads(threads)
      {
        int t = 0, nt = 1;
#ifdef _OPENMP
        t = omp_get_thread_num();
        nt = omp_get_num_threads();
#endif
        const std::size_t begin = lines * std::size_t(t) / std::size_t(nt) * kLineDoubles;
        const std::size_t end = lines * std::size_t(t + 1) / std::size_t(nt) * kLineDoubles;
        switch (kernel) {
          case StreamKernel::CopyOrdinary:
            for (std::size_t i = begin; i < end; i += kLanes) copy_block(a + i, b + i);
            break;
          case StreamKernel::CopyStreaming:
            for (std::size_t i = begin; i < end; i += kLanes) stream_block(a + i, b + i);
            store_fence();
            break;
          case StreamKernel::UpdateInPlace:
            for (std::size_t i = begin; i < end; i += kLanes) update_block(a + i, s);
            break;
        }
      }
    });
    if (kernel == StreamKernel::UpdateInPlace) scale = 1.0 / scale;
    best = std::min(best, seconds);
  }
  return 2.0 * sizeof(double) * double(n_) / best;
}

StreamFigures measure_stream_figures(std::size_t array_bytes, const std::vector<int>& threads,
                                     int repeats, std::ostream& out) {
  StreamFigures fig;
  StreamBandwidth stream(array_bytes);
  fig.array_bytes = stream.array_bytes();
  out << "STREAM bandwidth: two arrays of " << std::fixed << std::setprecision(0)
      << double(fig.array_bytes) / (1 << 20) << " MiB each (double), best of " << repeats
      << "; bytes counted as STREAM does, 2 x 8 per element (read + write),\n"
      << "  without the write-allocate read of ordinary stores. Streaming stores: "
      << streaming_store_instruction() << ".\n";
  const StreamKernel kernels[] = {StreamKernel::CopyOrdinary, StreamKernel::CopyStreaming,
                                  StreamKernel::UpdateInPlace};
  for (int t : threads)
    for (StreamKernel k : kernels) {
      const double bw = stream.measure(k, t, repeats);
      fig.by_threads[t][k] = bw;
      out << "  " << t << " thread" << (t == 1 ? " " : "s") << "  " << std::left << std::setw(24)
          << to_string(k) << std::right << std::setprecision(1) << std::setw(7) << bw / 1e9
          << " GB/s\n";
    }
  out << std::defaultfloat << std::setprecision(6) << std::flush;
  return fig;
}

}  // namespace bench

// bench_kernel_variants: the library's AA kernel against prototype variants
// (aa_kernel_zmm.h) on the same periodic lattice, with the STREAM bandwidth
// of the same run. It exists to measure suggested changes to the library's
// kernel before they are made; it reads the library's internal headers and
// is not an example of the public API.
#include <iostream>
#include <string>
#include <vector>

#include "aa_kernel.h"
#include "aa_kernel_zmm.h"
#include "bandwidth_ratio.h"
#include "cli.h"
#include "lattice_cases.h"
#include "lbm/collision.h"
#include "lbm/descriptors.h"
#include "lbm_names.h"
#include "periodic_box.h"
#include "stream_bandwidth.h"
#include "table.h"
#include "timing.h"

namespace {

// The forced kernels (a body force, as in a channel), even and odd steps.
template <class L, class R, class Coll>
bench::AaKernelPair<R> kernels_of(const std::string& variant) {
  if (variant == "library")
    return {&lbm::detail::aa_stream_collide<L, R, Coll, false>,
            &lbm::detail::aa_stream_collide<L, R, Coll, true>};
  if (variant == "zmm")
    return {&bench::aa_stream_collide_zmm<L, R, Coll, false>,
            &bench::aa_stream_collide_zmm<L, R, Coll, true>};
  throw std::invalid_argument("unknown variant '" + variant + "' (library, zmm)");
}

template <class L, class R>
bench::AaKernelPair<R> kernels_of(const std::string& variant, lbm::Collision c) {
  if (c == lbm::Collision::TRT) return kernels_of<L, R, lbm::TRT<L, R, true>>(variant);
  return kernels_of<L, R, lbm::BGK<L, R, true>>(variant);
}

struct Settings {
  double tau, force, warmup, target;
  int repeats;
  long check_steps;
};

template <class L, class R>
void run_case(const bench::LatticeCase& c, const std::string& precision, lbm::Collision coll,
              const std::vector<std::string>& variants, const std::vector<int>& threads,
              const Settings& s, const bench::StreamFigures& stream, bench::Table& table) {
  using Box = bench::PeriodicBox<L, R>;
  Box box(c.nx, c.ny, c.nz, s.tau, coll, s.force);
  // The reference for the agreement check: the library kernel on 1 thread.
  Box reference(c.nx, c.ny, c.nz, s.tau, coll, s.force);
  reference.step(s.check_steps, kernels_of<L, R>("library", coll), 1);
  const double bytes_per_update = 2.0 * L::Q * sizeof(R);
  for (const std::string& v : variants) {
    const bench::AaKernelPair<R> k = kernels_of<L, R>(v, coll);
    box.initialise();
    box.step(s.check_steps, k, threads.back());
    const double diff = box.max_difference(reference);
    for (int t : threads) {
      box.initialise();
      const bench::StepTiming tm = bench::time_steps([&](long n) { box.step(n, k, t); }, s.warmup,
                                                     s.target, s.repeats, 2);
      const double mlups = double(box.cells()) * double(tm.steps) / tm.seconds / 1e6;
      std::vector<std::string> row = {c.label, precision, lbm::to_string(coll), v,
                                      std::to_string(t), std::to_string(tm.steps),
                                      bench::fixed(tm.seconds, 3)};
      for (const std::string& x : bench::bandwidth_ratio_cells(mlups, bytes_per_update, stream, t))
        row.push_back(x);
      row.push_back(bench::sci(diff, 2));
      table.add_row(row);
    }
  }
}

}  // namespace

namespace {
int benchmark_main(int argc, char** argv) {
  bench::Options opt(argc, argv,
                     "The library's AA kernel against prototype variants on a periodic lattice,\n"
                     "in MLUPS and as a fraction of the STREAM bandwidth of the same run.\n"
                     "max_diff: largest population difference from the library kernel after\n"
                     "--check-steps steps (rounding differences only are expected).");
  const auto cases = opt.words("cases", "D2Q9:4000x4000,D3Q19:256", "lattices STENCIL:NXxNY[xNZ], periodic");
  const auto precisions = opt.words("precisions", "double,single", "storage precisions");
  const auto collisions = opt.words("collisions", "bgk,trt", "collision operators (bgk, trt)");
  const auto variants = opt.words("variants", "library,zmm",
                                  "kernels to time: library; zmm (the same asking for 512-bit "
                                  "vectors by a target attribute, for builds without "
                                  "-mprefer-vector-width=512)");
  const auto thread_list = opt.integers("threads", "1,2", "OpenMP thread counts");
  Settings s;
  s.tau = opt.real("tau", 0.8, "relaxation time");
  s.force = opt.real("force", 1e-6, "body force along x (lattice units)");
  s.warmup = opt.real("warmup", 0.3, "warm-up seconds per measurement");
  s.target = opt.real("seconds", 1.0, "approximate seconds per timed repeat");
  s.repeats = int(opt.integer("repeats", 3, "timed repeats (the fastest is kept)"));
  s.check_steps = opt.integer("check-steps", 4, "steps of the agreement check (even)");
  const double stream_mib = opt.real("stream-mib", 2048, "STREAM array size, MiB per array");
  const int stream_repeats = int(opt.integer("stream-repeats", 5, "STREAM repeats (best kept)"));
  const std::string csv = opt.text("csv", "", "CSV output path (optional)");
  opt.finish();

  const std::vector<int> threads(thread_list.begin(), thread_list.end());
  std::cout << bench::aa_bytes_model_text() << "\n";
  const bench::StreamFigures stream = bench::measure_stream_figures(
      std::size_t(stream_mib * (1 << 20)), threads, stream_repeats, std::cout);
  std::cout << "\nPeriodic lattice, Guo body force " << s.force << ", tau " << s.tau
            << "; kernel and halo passes only.\n\n";

  std::vector<std::string> columns = {"case", "precision", "collision", "variant", "threads",
                                      "steps", "seconds"};
  for (const std::string& c : bench::bandwidth_ratio_columns()) columns.push_back(c);
  columns.push_back("max_diff");
  bench::Table table(columns, csv);

  for (const std::string& cw : cases) {
    const bench::LatticeCase c = bench::parse_case(cw);
    for (const std::string& pw : precisions)
      for (const std::string& colw : collisions) {
        const lbm::Precision p = bench::parse_precision(pw);
        const lbm::Collision coll = bench::parse_collision(colw);
        const bool d3 = c.stencil == lbm::Stencil::D3Q19;
        if (d3 && p == lbm::Precision::Double)
          run_case<lbm::D3Q19, double>(c, pw, coll, variants, threads, s, stream, table);
        else if (d3)
          run_case<lbm::D3Q19, float>(c, pw, coll, variants, threads, s, stream, table);
        else if (p == lbm::Precision::Double)
          run_case<lbm::D2Q9, double>(c, pw, coll, variants, threads, s, stream, table);
        else
          run_case<lbm::D2Q9, float>(c, pw, coll, variants, threads, s, stream, table);
      }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return bench::run_guarded(benchmark_main, argc, argv); }

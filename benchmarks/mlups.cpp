// bench_mlups: lattice updates per second of the lattice library beside the
// memory bandwidth of the same machine, measured in the same run.
//
// Bytes model (see bandwidth_ratio.h): one AA update of a cell moves
// 2 Q sizeof(real) bytes. Of the STREAM figures the streaming-store copy and
// the in-place update are the fair ceilings (no read-for-ownership, as in
// the kernel); the ordinary-store copy also pays an uncounted write-allocate.
#include <iostream>
#include <string>
#include <vector>

#include "bandwidth_ratio.h"
#include "cli.h"
#include "lattice_cases.h"
#include "lbm/lattice.h"
#include "lbm_names.h"
#include "stream_bandwidth.h"
#include "table.h"
#include "timing.h"

namespace {
int benchmark_main(int argc, char** argv) {
  bench::Options opt(argc, argv,
                     "Million fluid-cell updates per second (MLUPS) of the lattice library,\n"
                     "beside the STREAM bandwidth of the same run and the ratio\n"
                     "(MLUPS x 2 Q sizeof(real)) / bandwidth.");
  const auto cases = opt.words("cases", "D2Q9:500x100,D2Q9:4000x4000,D3Q19:100,D3Q19:256",
                               "lattices STENCIL:NXxNY[xNZ]; channel_y faces (periodic x and z, "
                               "walls on the y faces)");
  const auto precisions = opt.words("precisions", "double,single", "storage precisions");
  const auto collisions = opt.words("collisions", "bgk,trt", "collision operators (bgk, trt)");
  const auto thread_list = opt.integers("threads", "1,2", "OpenMP thread counts");
  const double tau = opt.real("tau", 0.8, "relaxation time");
  const double force = opt.real("force", 1e-6, "body force along x (lattice units)");
  const double warmup = opt.real("warmup", 0.3, "warm-up seconds per configuration");
  const double target = opt.real("seconds", 1.0, "approximate seconds per timed repeat");
  const int repeats = int(opt.integer("repeats", 3, "timed repeats (the fastest is kept)"));
  const long min_steps = opt.integer("min-steps", 2, "minimum steps per repeat");
  const double stream_mib = opt.real("stream-mib", 2048, "STREAM array size, MiB per array");
  const int stream_repeats = int(opt.integer("stream-repeats", 5, "STREAM repeats (best kept)"));
  const std::string csv = opt.text("csv", "", "CSV output path (optional)");
  opt.finish();

  const std::vector<int> threads(thread_list.begin(), thread_list.end());
  std::vector<bench::LatticeCase> parsed;
  for (const std::string& c : cases) parsed.push_back(bench::parse_case(c));

  std::cout << bench::aa_bytes_model_text() << "\n";
  const bench::StreamFigures stream = bench::measure_stream_figures(
      std::size_t(stream_mib * (1 << 20)), threads, stream_repeats, std::cout);
  std::cout << "\nLattice: channel_y faces, Guo body force " << force << " along x, tau " << tau
            << ", watchdog off (its check is an extra pass, not part of the kernel);\n"
            << "  fastest of " << repeats << " repeats after " << warmup << " s of warm-up.\n\n";

  std::vector<std::string> columns = {"case", "precision", "collision", "threads", "pop_MiB",
                                      "steps", "seconds"};
  for (const std::string& c : bench::bandwidth_ratio_columns()) columns.push_back(c);
  bench::Table table(columns, csv);

  for (const bench::LatticeCase& c : parsed)
    for (const std::string& pw : precisions)
      for (const std::string& cw : collisions)
        for (int t : threads) {
          lbm::Config cfg;
          cfg.stencil = c.stencil;
          cfg.nx = c.nx;
          cfg.ny = c.ny;
          cfg.nz = c.nz;
          cfg.faces = lbm::channel_y();
          cfg.tau = tau;
          cfg.collision = bench::parse_collision(cw);
          cfg.body_force = {force, 0.0, 0.0};
          cfg.precision = bench::parse_precision(pw);
          cfg.threads = t;
          cfg.watchdog.interval = 0;
          auto lat = lbm::make_lattice(cfg);
          lat->initialise_equilibrium(1.0, {0.0, 0.0, 0.0});

          const double real_bytes = double(bench::bytes_per_population(cfg.precision));
          const double bytes_per_update = 2.0 * c.q() * real_bytes;
          const double pop_mib = c.padded_cells() * c.q() * real_bytes / (1 << 20);
          const bench::StepTiming tm =
              bench::time_steps([&](long n) { lat->step(n); }, warmup, target, repeats, min_steps);
          const double mlups = double(lat->fluid_cells()) * double(tm.steps) / tm.seconds / 1e6;

          std::vector<std::string> row = {c.label, pw, lbm::to_string(cfg.collision),
                                          std::to_string(t), bench::fixed(pop_mib, 1),
                                          std::to_string(tm.steps), bench::fixed(tm.seconds, 3)};
          for (const std::string& s : bench::bandwidth_ratio_cells(mlups, bytes_per_update, stream, t))
            row.push_back(s);
          table.add_row(row);
        }
  std::cout << "\nTarget for the in-place kernel: ratio_nt >= 0.85 on lattices far larger than the "
               "cache\n(pop_MiB well above the last-level cache; smaller lattices run from cache "
               "and may exceed 1).\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return bench::run_guarded(benchmark_main, argc, argv); }

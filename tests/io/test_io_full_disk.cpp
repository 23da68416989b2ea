// A full disk while writing fields or a checkpoint must end in an exception
// that says what failed, with nothing of HDF5 left open: before, a failed
// write left a file id behind, and the process crashed afterwards in HDF5's
// clean-up inside MPI_Finalize (a segmentation fault instead of the
// message, on 1 and 2 ranks).
//
//   test_io_full_disk FOLDER                 (1 rank)
//   mpirun -np 2 test_io_full_disk FOLDER    (each rank half of the lattice)
//
// The full disk is a file-size limit (RLIMIT_FSIZE, with SIGXFSZ ignored, so
// that a write past it fails with EFBIG as one past the end of a full disk
// fails with ENOSPC), set on every rank after MPI_Init (Open MPI's own
// shared-memory files need room while it starts). For each limit, from none
// at all to one byte short of the whole file, the field write and the
// checkpoint must throw, naming the file; afterwards no HDF5 object may be
// open (H5Fget_obj_count), no temporary may remain, and the previous field
// file and checkpoint must be as they were. With room to spare (64 kB above
// the file's size) both writes succeed again. Last, H5close and MPI_Finalize
// must return: the program prints "finalised" after them.
#include <hdf5.h>
#include <mpi.h>
#include <sys/resource.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "check.h"
#include "lbm/checkpoint.h"
#include "lbm/field_writer.h"

namespace fs = std::filesystem;
using lbdem_test::check_true;

namespace {

constexpr int nx = 48, ny = 24;

// The limit applies to every file this process writes from now on; the
// hard limit stays, so it can be raised again without privileges.
void limit_file_size(rlim_t bytes) {
  rlimit r{};
  getrlimit(RLIMIT_FSIZE, &r);
  r.rlim_cur = bytes;
  if (setrlimit(RLIMIT_FSIZE, &r) != 0) {
    std::perror("setrlimit(RLIMIT_FSIZE)");
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
}
void unlimit_file_size() { limit_file_size(RLIM_INFINITY); }

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Open HDF5 objects of every kind in every file (a failed close leaves its
// file id counted here).
ssize_t open_hdf5_objects() { return H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); }

// A check passes when it holds on every rank; rank 0 reports it.
void check_all(const std::string& what, bool ok) {
  int v = ok ? 1 : 0, rank = 0;
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) check_true(what, v == 1);
}

// Runs `write` under a file-size limit of `limit` bytes; returns the
// message it threw ("" if it did not throw).
template <class Write>
std::string write_under_limit(rlim_t limit, Write write) {
  std::string message;
  limit_file_size(limit);
  try {
    write();
  } catch (const std::exception& e) {
    message = e.what();
  }
  unlimit_file_size();
  return message;
}

// The checks; the lattice, writer and files are gone when it returns.
void run(const std::string& folder) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (rank == 0) {
    fs::remove_all(folder);
    fs::create_directories(folder);
  }
  MPI_Barrier(MPI_COMM_WORLD);

  // A channel of nx x ny cells, halved along x on 2 ranks.
  const int lo = nx * rank / ranks, hi = nx * (rank + 1) / ranks;
  lbm::Config cfg;
  cfg.stencil = lbm::Stencil::D2Q9;
  cfg.nx = hi - lo;
  cfg.ny = ny;
  cfg.faces = lbm::channel_y();
  cfg.tau = 0.8;
  cfg.body_force = {1e-5, 0.0, 0.0};
  cfg.threads = 1;
  cfg.watchdog.interval = 0;
  cfg.decomposition.comm = MPI_COMM_WORLD;
  cfg.decomposition.global = {nx, ny, 1};
  cfg.decomposition.offset = {lo, 0, 0};
  auto lattice = lbm::make_lattice(cfg);
  lattice->initialise_equilibrium(1.0, {0.0, 0.0, 0.0});
  for (int t = 0; t < 5; ++t) lattice->step();

  lbm::FieldWriterConfig out;
  out.folder = folder;
  out.basename = "fluid";
  out.lattice_size = {nx, ny, 1};
  out.block.offset = {lo, 0, 0};
  out.block.size = {hi - lo, ny, 1};
  out.units = lbm::OutputUnits::Both;
  out.scale.dx = 1e-5;
  out.scale.dt = 1e-5;
  out.scale.rho_f = 1000.0;
  lbm::FieldWriter writer(out, MPI_COMM_WORLD);
  const std::string checkpoint = folder + "/checkpoint.h5";

  // Whole files without a limit: their sizes, and the previous versions the
  // failed writes must leave alone.
  writer.write(0, 0.0, *lattice);
  lbm::write_checkpoint(checkpoint, *lattice, nullptr, {{"dem_step", 5}});
  const std::string fields0 = writer.file_path(0);
  const rlim_t field_size = rlim_t(fs::file_size(fields0)), checkpoint_size = rlim_t(fs::file_size(checkpoint));
  const std::string fields_before = read_bytes(fields0), checkpoint_before = read_bytes(checkpoint);
  if (rank == 0)
    std::printf("field file %llu bytes, checkpoint %llu bytes, on %d rank(s)\n", (unsigned long long)field_size,
                (unsigned long long)checkpoint_size, ranks);

  struct Target {
    const char* what;
    rlim_t size;
    std::string path;  // the file the write makes
    std::function<void()> write;
  };
  const auto write_fields = [&] { writer.write(0, 0.0, *lattice); };
  const auto write_checkpoint = [&] { lbm::write_checkpoint(checkpoint, *lattice, nullptr, {{"dem_step", 6}}); };
  const std::vector<Target> targets{{"fields", field_size, fields0, write_fields},
                                    {"checkpoint", checkpoint_size, checkpoint, write_checkpoint}};
  for (const Target& t : targets) {
    // From no room at all, through HDF5's first metadata, half the data, to
    // the last bytes of the file.
    for (rlim_t limit : {rlim_t(0), rlim_t(100), rlim_t(2048), rlim_t(8192), t.size / 2, t.size - 4096, t.size - 1}) {
      const std::string message = write_under_limit(limit, t.write);
      const ssize_t open = open_hdf5_objects();
      if (rank == 0)
        std::printf("  %s, limit %llu bytes -> \"%s\"\n", t.what, (unsigned long long)limit, message.c_str());
      const std::string at = std::string(t.what) + " with room for " + std::to_string(limit) + " bytes: ";
      check_all(at + "the write throws, naming the file",
                message.find(fs::path(t.path).filename().string()) != std::string::npos);
      check_all(at + "no HDF5 object is left open (" + std::to_string(open) + " open)", open == 0);
      MPI_Barrier(MPI_COMM_WORLD);
      check_all(at + "no temporary remains", !fs::exists(t.path + ".tmp"));
      check_all(at + "the previous file is as it was",
                read_bytes(t.path) == (t.path == checkpoint ? checkpoint_before : fields_before));
    }
    const std::string message = write_under_limit(t.size + 65536, t.write);
    check_all(std::string(t.what) + " with 64 kB to spare: the write succeeds (" + message + ")", message.empty());
  }
  auto restored = lbm::make_lattice(cfg);
  const lbm::CheckpointHeader h = lbm::read_checkpoint(checkpoint, *restored);
  check_all("the checkpoint written with room to spare reads back (DEM step 6)",
            h.counters.at("dem_step") == 6 && restored->time() == 5);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  // Lines reach the log as they are printed, even if the process crashes.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // A write past the limit must fail with EFBIG, not kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (argc != 2) {
    if (rank == 0) std::fprintf(stderr, "usage: [mpirun -np 2] test_io_full_disk FOLDER\n");
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  run(argv[1]);
  check_all("nothing of HDF5 is open at the end", open_hdf5_objects() == 0);
  const int status = rank == 0 ? lbdem_test::summary() : 0;
  H5close();
  MPI_Finalize();
  if (rank == 0) std::printf("finalised: H5close and MPI_Finalize returned\n");
  return status;
}

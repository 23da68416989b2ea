// Writes the cases of io_test_cases.h, two output steps each, into FOLDER,
// on any number of ranks (each rank its slab of the lattice), and beside
// them the reference its own fields give, for check_io_files.py:
//   reference.txt            per case: size, units, scale, outputs
//   <case>_<step>.ref        raw rho, ux, uy, uz (float64), flag (uint8),
//                            particle id (int32, when written), x fastest
//
//   test_io_write_cases FOLDER
#include <mpi.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "io_test_cases.h"

namespace {

void write_raw(std::FILE* f, const void* data, std::size_t bytes, const std::string& path) {
  if (std::fwrite(data, 1, bytes, f) != bytes) throw std::runtime_error("cannot write " + path);
}

void dump_reference(const std::string& path, const lbm::Fields& f, const std::vector<lbm::CellFlag>& flags,
                    const std::vector<std::int32_t>& ids) {
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) throw std::runtime_error("cannot create " + path);
  for (const auto* v : {&f.rho, &f.ux, &f.uy, &f.uz}) write_raw(out, v->data(), v->size() * sizeof(double), path);
  write_raw(out, flags.data(), flags.size(), path);
  write_raw(out, ids.data(), ids.size() * sizeof(std::int32_t), path);
  if (std::fclose(out) != 0) throw std::runtime_error("cannot close " + path);
}

void describe(std::FILE* ref, const io_test::Case& k) {
  const auto& o = k.output;
  std::fprintf(ref, "case %s\nsize %d %d %d\nunits %s\nsingle_precision %d\n", k.name.c_str(),
               o.lattice_size[0], o.lattice_size[1], o.lattice_size[2], lbm::to_string(o.units),
               int(o.single_precision));
  std::fprintf(ref, "datasets%s%s%s%s\n", o.density ? " density" : "", o.velocity ? " velocity" : "",
               o.flag ? " flag" : "", o.particle_id ? " particle_id" : "");
  if (o.scale.dx)
    std::fprintf(ref, "scale %.17g %.17g %.17g\norigin %.17g %.17g %.17g\n", *o.scale.dx, *o.scale.dt,
                 *o.scale.rho_f, o.scale.origin[0], o.scale.origin[1], o.scale.origin[2]);
}

void run(const std::string& folder) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  std::FILE* ref = nullptr;
  if (rank == 0) {
    // The writer creates the folder; the reference goes beside its files.
    std::filesystem::create_directories(folder);
    ref = std::fopen((folder + "/reference.txt").c_str(), "w");
    if (!ref) throw std::runtime_error("cannot create " + folder + "/reference.txt");
  }

  for (io_test::Case& k : io_test::make_cases(folder)) {
    lbm::FieldWriterConfig out = k.output;
    const auto& n = out.lattice_size;
    // One rank keeps the default block (the whole lattice).
    if (ranks > 1) out.block = io_test::slab(n, k.split_axis, rank, ranks);
    lbm::FieldWriter writer(out);
    if (ref) describe(ref, k);

    for (long step : k.steps) {
      k.lattice->step(step - k.lattice->time());
      const double time = out.units == lbm::OutputUnits::Lattice ? double(step) : step * *out.scale.dt;
      const lbm::Fields f = k.lattice->fields();
      const std::vector<lbm::CellFlag> flags = lbm::interior_flags(*k.lattice);
      if (ranks == 1 && !out.particle_id) {
        writer.write(step, time, *k.lattice);  // the Lattice overload
      } else {
        const lbm::LatticeBlock& block = writer.config().block;
        const std::vector<std::int32_t> ids =
            out.particle_id ? io_test::cut(k.particle_ids, n, block) : std::vector<std::int32_t>();
        writer.write(step, time, io_test::cut(f, block), io_test::cut(flags, n, block),
                     out.particle_id ? &ids : nullptr);
      }
      if (ref) {
        const std::string name = k.name + "_" + std::to_string(step) + ".ref";
        dump_reference(folder + "/" + name, f, flags, k.particle_ids);
        std::fprintf(ref, "output %ld %.17g %s %s\n", step, time, name.c_str(),
                     writer.file_name(step).c_str());
      }
    }
    if (ref) std::fprintf(ref, "end\n");
  }
  if (ref && std::fclose(ref) != 0) throw std::runtime_error("cannot close reference.txt");
  if (rank == 0) std::printf("wrote %d-rank output to %s\n", ranks, folder.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FOLDER\n", argv[0]);
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  try {
    run(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "test_io_write_cases: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
  return 0;
}

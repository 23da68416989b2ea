// A damaged checkpoint is refused, naming the file and the dataset: "checksum
// mismatch: the checkpoint is damaged". What it catches: HDF5 reads a file
// with a stretch of its data zeroed, or one bit of it flipped, without a
// word (the datasets carry no checksum of HDF5's own), and before every
// dataset carried a checksum such a checkpoint resumed the run into a wrong
// state: zeroed populations, a fluid cell turned into a wall.
//
//   test_checkpoint_damage FOLDER                 (1 rank)
//   mpirun -np 2 test_checkpoint_damage FOLDER    (written and read in 2 blocks)
//
// The case of the restart tests (D3Q19, 24 x 18 x 14, two particles, a
// moving-wall patch, so the file holds all four datasets, 1.1 MB) runs 8
// steps and writes a checkpoint. Copies of it are damaged by rank 0, where
// HDF5 says the datasets' data lie (H5Dget_offset, so the damage lands in
// the data and not in unused space or metadata), and read on every rank:
//   - 200 kB zeroed in the middle of the file, inside /populations (checked);
//     HDF5 itself reads the copy without complaint (checked);
//   - one bit flipped in the middle of each dataset's data, one copy each;
//   - the checksum attribute of /populations removed;
//   - format version 1 (before checksums): refused as such.
// Each read must throw on every rank with the words given, and leave the
// lattice as it was (time 0). The undamaged checkpoint must read back.
#include <hdf5.h>
#include <mpi.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <string>
#include <vector>

#include "check.h"
#include "lbm/checkpoint.h"
#include "restart_case.h"

using lbdem_test::check_true;
namespace fs = std::filesystem;

namespace {

int rank_in_world() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

// A check passes when it holds on every rank; rank 0 reports it.
void check_all(const std::string& what, bool ok) {
  int v = ok ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (rank_in_world() == 0) check_true(what, v == 1);
}

struct Extent {
  haddr_t offset;
  hsize_t bytes;
};

// Where the data of dataset `name` lie in the file (contiguous storage).
Extent data_extent(const std::string& path, const char* name) {
  Extent e{HADDR_UNDEF, 0};
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
  e.offset = H5Dget_offset(dataset);
  e.bytes = H5Dget_storage_size(dataset);
  H5Dclose(dataset);
  H5Fclose(file);
  return e;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

// HDF5 alone reads all of /populations of `path` without an error.
bool hdf5_reads_populations(const std::string& path) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t dataset = H5Dopen2(file, "populations", H5P_DEFAULT);
  const hid_t space = H5Dget_space(dataset);
  std::vector<double> values(std::size_t(H5Sget_simple_extent_npoints(space)));
  const herr_t status = H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Sclose(space);
  H5Dclose(dataset);
  H5Fclose(file);
  return file >= 0 && status >= 0;
}

// This rank's block of the case (the whole lattice on 1 rank).
restart_case::Block my_block(const restart_case::Case& c) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  return restart_case::make_block(c, ranks > 1 ? MPI_COMM_WORLD : MPI_COMM_NULL, ranks, rank_in_world());
}

// Reads `path` into `b` with a fresh coupling; returns what the read threw
// ("" for nothing).
std::string read_into(const restart_case::Case& c, const std::string& path, restart_case::Block& b) {
  lbm::ParticleCoupling coupling(*b.lattice, c.options);
  try {
    lbm::read_checkpoint(path, *b.lattice, &coupling);
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

// A fresh block reads `path`: the read must throw, on every rank, a message
// with every part, and leave the lattice at time 0.
void refused(const std::string& what, const restart_case::Case& c, const std::string& path,
             std::initializer_list<std::string> parts) {
  restart_case::Block b = my_block(c);
  const std::string message = read_into(c, path, b);
  bool ok = !message.empty();
  for (const std::string& p : parts) ok = ok && message.find(p) != std::string::npos;
  if (rank_in_world() == 0) std::printf("  %s -> \"%s\"\n", what.c_str(), message.c_str());
  check_all(what + ": refused with the file, the dataset and the words", ok);
  check_all(what + ": the refused read leaves the lattice at time 0", b.lattice->time() == 0);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const int rank = rank_in_world();
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (argc != 2) {
    if (rank == 0) std::fprintf(stderr, "usage: [mpirun -np 2] test_checkpoint_damage FOLDER\n");
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  const std::string folder = argv[1];
  if (rank == 0) {
    fs::remove_all(folder);
    fs::create_directories(folder);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string path = folder + "/good.h5";

  const restart_case::Case c = restart_case::make_case(true);
  {
    restart_case::Block w = my_block(c);
    restart_case::add_moving_patch(*w.lattice, w.offset);
    lbm::ParticleCoupling coupling(*w.lattice, c.options);
    for (long t = 0; t < 8; ++t) {
      coupling.map(restart_case::particles_at(c, t, w.offset));
      w.lattice->step();
      coupling.collect();
    }
    lbm::write_checkpoint(path, *w.lattice, &coupling);
    restart_case::Block r = my_block(c);
    const std::string message = read_into(c, path, r);
    double flag_mismatch = 0.0;
    const double diff = restart_case::block_difference(*r.lattice, *w.lattice, {0, 0, 0}, flag_mismatch);
    check_all("the undamaged checkpoint reads back whole (" + message + ")",
              message.empty() && r.lattice->time() == 8 && diff == 0.0 && flag_mismatch == 0.0);
  }

  // The damaged copies, made by rank 0 where HDF5 says the data lie.
  const char* datasets[] = {"populations", "flag", "wall_velocity", "cover_tag"};
  const std::string zeroed = folder + "/zeroed.h5", no_checksum = folder + "/no_checksum.h5",
                    version1 = folder + "/version1.h5";
  int zeroed_inside = 0, hdf5_reads_zeroed = 0;
  if (rank == 0) {
    const std::string good = read_bytes(path);
    std::printf("checkpoint of %zu bytes on %d rank(s); data of", good.size(), ranks);
    for (const char* name : datasets) {
      const Extent e = data_extent(path, name);
      std::printf(" /%s at %llu (%llu bytes)", name, (unsigned long long)e.offset, (unsigned long long)e.bytes);
      std::string copy = good;
      copy[std::size_t(e.offset + e.bytes / 2)] ^= 0x01;  // the lowest bit: a valid value still
      write_bytes(folder + "/flipped_" + name + ".h5", copy);
    }
    std::printf("\n");
    const std::size_t first = good.size() / 2 - 100 * 1024, last = first + 200 * 1024;
    std::string copy = good;
    std::fill(copy.begin() + std::ptrdiff_t(first), copy.begin() + std::ptrdiff_t(last), '\0');
    write_bytes(zeroed, copy);
    const Extent p = data_extent(path, "populations");
    zeroed_inside = first >= p.offset && last <= p.offset + p.bytes;
    std::printf("zeroed bytes %zu to %zu\n", first, last);
    hdf5_reads_zeroed = hdf5_reads_populations(zeroed);

    fs::copy_file(path, no_checksum);
    fs::copy_file(path, version1);
    const hid_t file = H5Fopen(no_checksum.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Adelete_by_name(file, "populations", "checksum", H5P_DEFAULT);
    H5Fclose(file);
    const hid_t old = H5Fopen(version1.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t attribute = H5Aopen(old, "format_version", H5P_DEFAULT);
    const int one = 1;
    H5Awrite(attribute, H5T_NATIVE_INT, &one);
    H5Aclose(attribute);
    H5Fclose(old);
  }
  MPI_Bcast(&zeroed_inside, 1, MPI_INT, 0, MPI_COMM_WORLD);  // also: the copies are in place
  MPI_Bcast(&hdf5_reads_zeroed, 1, MPI_INT, 0, MPI_COMM_WORLD);

  check_all("the 200 kB zeroed lie inside the data of /populations", zeroed_inside == 1);
  check_all("HDF5 itself reads the zeroed copy without an error", hdf5_reads_zeroed == 1);
  refused("200 kB zeroed in the middle of the file", c, zeroed,
          {zeroed, "dataset '/populations'", "checksum mismatch: the checkpoint is damaged"});
  for (const char* name : datasets) {
    const std::string copy = folder + "/flipped_" + std::string(name) + ".h5";
    refused("one bit flipped in /" + std::string(name), c, copy,
            {copy, "dataset '/" + std::string(name) + "'", "checksum mismatch: the checkpoint is damaged"});
  }
  refused("no checksum on /populations", c, no_checksum,
          {no_checksum, "dataset '/populations'", "no checksum attribute: the checkpoint is damaged"});
  refused("format version 1", c, version1,
          {version1, "format version 1, written before checkpoints carried checksums"});

  const int status = rank == 0 ? lbdem_test::summary() : 0;
  MPI_Finalize();
  return status;
}

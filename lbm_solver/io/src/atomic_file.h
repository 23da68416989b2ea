// Atomic replacement of output files: a file is written under a temporary
// name beside its final one and renamed when complete. rename() within one
// folder replaces the old file in a single step, so a reader (or a run
// killed mid-write) sees either the old file whole or the new one whole,
// never a truncated file under the final name. (This guards against killed
// processes, not against power loss: there is no fsync.)
#pragma once

#include <mpi.h>

#include <cstdint>
#include <string>

namespace lbm::io {

std::string temporary_path(const std::string& path);

// Rank 0 renames `temporary` to `path`; collective, throws on every rank.
void commit_file(MPI_Comm comm, const std::string& temporary, const std::string& path);

// Rank 0 writes `text` to `path` atomically; collective, throws on every rank.
// `text` matters on rank 0 only.
void write_text_atomically(MPI_Comm comm, const std::string& path, const std::string& text);

// Room on disk for a temporary HDF5 is about to write: rank 0 creates
// `temporary` (keeping what it holds) and allocates its first `bytes` bytes
// (posix_fallocate). Collective; throws on every rank when the disk is full,
// the quota is spent or the file-size limit is lower. Call it before
// H5Fcreate, so that a full disk fails with nothing of HDF5 open, and again
// right after it (H5Fcreate truncates the file, which frees the room), so
// that the data written next cannot find the disk full. Why: in HDF5 1.10 a
// write that fails for want of room makes the file's close fail too (the
// close must write metadata and set the file's size), and a failed H5Fclose
// frees the file but keeps its id (HDF5 bug HDFFV-11052, fixed in 1.14.1),
// so the library's own clean-up in MPI_Finalize or at exit crashes on it.
// HDF5 sets the file's size to what it used when it closes the file, so the
// room reserved beyond that is given back. A temporary that cannot be opened
// is left to H5Fcreate to report, and a file system that cannot allocate
// ahead (EOPNOTSUPP, EINVAL) is written without a reservation.
void reserve_space(MPI_Comm comm, const std::string& temporary, std::uint64_t bytes);

// What to reserve for a file of `data_bytes` of datasets: HDF5's own share
// (superblock, object headers, attributes) is 4-5 kB in the field files and
// checkpoints; 32 kB are allowed for it. A disk with less room to spare than
// that is refused, though the file might just have fitted.
inline std::uint64_t reserve_bytes(std::uint64_t data_bytes) { return data_bytes + 32 * 1024; }

// Rank 0 removes a temporary left by a failed write; never throws.
void discard_temporary(MPI_Comm comm, const std::string& temporary);

}  // namespace lbm::io

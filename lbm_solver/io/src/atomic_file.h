// Atomic replacement of output files: a file is written under a temporary
// name beside its final one and renamed when complete. rename() within one
// folder replaces the old file in a single step, so a reader (or a run
// killed mid-write) sees either the old file whole or the new one whole,
// never a truncated file under the final name. (This guards against killed
// processes, not against power loss: there is no fsync.)
#pragma once

#include <mpi.h>

#include <string>

namespace lbm::io {

std::string temporary_path(const std::string& path);

// Rank 0 renames `temporary` to `path`; collective, throws on every rank.
void commit_file(MPI_Comm comm, const std::string& temporary, const std::string& path);

// Rank 0 writes `text` to `path` atomically; collective, throws on every rank.
// `text` matters on rank 0 only.
void write_text_atomically(MPI_Comm comm, const std::string& path, const std::string& text);

// Rank 0 removes a temporary left by a failed write; never throws.
void discard_temporary(MPI_Comm comm, const std::string& temporary);

}  // namespace lbm::io

#include "atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "collective_errors.h"

namespace lbm::io {
namespace {

[[noreturn]] void throw_errno(const std::string& what, const std::string& path, int error) {
  throw std::runtime_error("lbm_io: " + what + " failed for '" + path +
                           "': " + std::strerror(error));
}

void rename_or_throw(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) throw_errno("rename to '" + to + "'", from, errno);
}

}  // namespace

std::string temporary_path(const std::string& path) { return path + ".tmp"; }

void commit_file(MPI_Comm comm, const std::string& temporary, const std::string& path) {
  run_on_root(comm, [&] { rename_or_throw(temporary, path); });
}

void write_text_atomically(MPI_Comm comm, const std::string& path, const std::string& text) {
  const std::string temporary = temporary_path(path);
  run_on_root(comm, [&] {
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (!file) throw_errno("fopen", temporary, errno);
    const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
    const int write_error = errno;
    // fclose flushes the buffer: its failure (a full disk) counts as well.
    if (std::fclose(file) != 0 || !written) {
      const int error = written ? errno : write_error;
      std::remove(temporary.c_str());
      throw_errno("writing", temporary, error);
    }
    rename_or_throw(temporary, path);
  });
}

void reserve_space(MPI_Comm comm, const std::string& temporary, std::uint64_t bytes) {
  run_on_root(comm, [&] {
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) return;
    const int error = posix_fallocate(fd, 0, off_t(bytes));  // returns the error, errno is not set
    ::close(fd);
    if (error == ENOSPC || error == EFBIG || error == EDQUOT)
      throw std::runtime_error("lbm_io: no room for '" + temporary + "': reserving its " + std::to_string(bytes) +
                               " bytes failed: " + std::strerror(error));
  });
}

void discard_temporary(MPI_Comm comm, const std::string& temporary) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) std::remove(temporary.c_str());
}

}  // namespace lbm::io

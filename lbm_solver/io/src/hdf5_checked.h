// Checked HDF5 C calls: every failure becomes an exception that names the
// HDF5 call, the object and the file, plus HDF5's own innermost reason.
#pragma once

#include <hdf5.h>

#include <string>

namespace lbm::io {

[[noreturn]] void throw_hdf5_error(const char* call, const std::string& object,
                                   const std::string& file);

// An identifier a call returned: negative means the call failed.
inline hid_t checked(hid_t id, const char* call, const std::string& object, const std::string& file) {
  if (id < 0) throw_hdf5_error(call, object, file);
  return id;
}

// Status of a call that returns herr_t.
inline void check(herr_t status, const char* call, const std::string& object,
                  const std::string& file) {
  if (status < 0) throw_hdf5_error(call, object, file);
}

// Owns an HDF5 identifier. close() reports a failed close (a file's close is
// where its data reach the disk); the destructor, run while unwinding after an
// error, closes silently. Neither can undo a failed H5Fclose: HDF5 1.10 then
// keeps an id to a freed file and crashes on it at exit, which is why the
// writers reserve a file's room on disk before HDF5 writes it (reserve_space
// in atomic_file.h).
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle();
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  void close(const char* call, const std::string& object, const std::string& file);

 private:
  hid_t id_;
  Closer closer_;
};

}  // namespace lbm::io

#include "bandwidth_ratio.h"

#include "table.h"

namespace bench {

std::vector<std::string> bandwidth_ratio_columns() {
  return {"MLUPS",  "B_per_update", "kernel_GBs", "copy_GBs",  "nt_GBs",
          "update_GBs", "ratio_copy", "ratio_nt", "ratio_update"};
}

std::vector<std::string> bandwidth_ratio_cells(double mlups, double bytes_per_update,
                                               const StreamFigures& stream, int threads) {
  const double kernel_bw = mlups * 1e6 * bytes_per_update;
  const double copy = stream.at(threads, StreamKernel::CopyOrdinary);
  const double nt = stream.at(threads, StreamKernel::CopyStreaming);
  const double upd = stream.at(threads, StreamKernel::UpdateInPlace);
  return {fixed(mlups, 1),         fixed(bytes_per_update, 0), fixed(kernel_bw / 1e9, 2),
          fixed(copy / 1e9, 2),    fixed(nt / 1e9, 2),         fixed(upd / 1e9, 2),
          fixed(kernel_bw / copy, 3), fixed(kernel_bw / nt, 3), fixed(kernel_bw / upd, 3)};
}

const char* aa_bytes_model_text() {
  return "Bytes per fluid-cell update: 2 Q sizeof(real). The AA pattern updates in place: each\n"
         "  population is read once and written once per update; there is no write-allocate\n"
         "  (every line written was just read) and no second lattice.\n"
         "  D2Q9: 144 B double, 72 B single; D3Q19: 304 B double, 152 B single.\n"
         "ratio_* = MLUPS x 2 Q sizeof(real) / STREAM bandwidth at the same thread count\n"
         "  (copy: ordinary stores, nt: streaming stores, update: in-place a = s a).\n";
}

}  // namespace bench

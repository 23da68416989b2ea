// The columns that put a measured update rate beside the STREAM bandwidth of
// the same run, shared by bench_mlups and bench_kernel_variants.
//
//   kernel_GBs = MLUPS x bytes_per_update
//   ratio_X    = kernel_GBs / bandwidth X at the same thread count
// with X = copy (ordinary stores), nt (streaming stores), update (in place).
#pragma once

#include <string>
#include <vector>

#include "stream_bandwidth.h"

namespace bench {

std::vector<std::string> bandwidth_ratio_columns();
std::vector<std::string> bandwidth_ratio_cells(double mlups, double bytes_per_update,
                                               const StreamFigures& stream, int threads);

// The bytes-per-update model, printed at the top of the programs' output.
const char* aa_bytes_model_text();

}  // namespace bench

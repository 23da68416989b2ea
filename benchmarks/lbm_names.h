// Command-line spellings of the lattice library's choices.
#pragma once

#include <string>

#include "lbm/lattice.h"

namespace bench {

lbm::Precision parse_precision(const std::string& word);  // "double" | "single"
lbm::Collision parse_collision(const std::string& word);  // "bgk" | "trt"
std::size_t bytes_per_population(lbm::Precision p);

}  // namespace bench

#include "lbm_names.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace bench {

static std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

lbm::Precision parse_precision(const std::string& word) {
  const std::string w = lower(word);
  if (w == "double" || w == "d" || w == "fp64") return lbm::Precision::Double;
  if (w == "single" || w == "float" || w == "s" || w == "fp32") return lbm::Precision::Single;
  throw std::invalid_argument("unknown precision '" + word + "' (double or single)");
}

lbm::Collision parse_collision(const std::string& word) {
  const std::string w = lower(word);
  if (w == "bgk") return lbm::Collision::BGK;
  if (w == "trt") return lbm::Collision::TRT;
  throw std::invalid_argument("unknown collision '" + word + "' (bgk or trt)");
}

std::size_t bytes_per_population(lbm::Precision p) {
  return p == lbm::Precision::Double ? sizeof(double) : sizeof(float);
}

}  // namespace bench

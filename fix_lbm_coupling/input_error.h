// InputError: a deck asked for something the coupling cannot do. The message
// names the keyword or box property and the offending value; the fix turns it
// into LIGGGHTS' error->all(). The pieces that throw it know nothing of
// LIGGGHTS, so they are unit-tested on their own.
#pragma once

#include <stdexcept>
#include <string>

namespace lbdem {

struct InputError : std::invalid_argument {
  explicit InputError(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace lbdem

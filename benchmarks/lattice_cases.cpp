#include "lattice_cases.h"

#include <stdexcept>
#include <vector>

#include "cli.h"

namespace bench {

LatticeCase parse_case(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument("case '" + text + "': expected STENCIL:SIZE, e.g. D2Q9:500x100");
  const std::string st = text.substr(0, colon);
  LatticeCase c{text, lbm::Stencil::D2Q9, 1, 1, 1};
  if (st == "D2Q9" || st == "d2q9") c.stencil = lbm::Stencil::D2Q9;
  else if (st == "D3Q19" || st == "d3q19") c.stencil = lbm::Stencil::D3Q19;
  else throw std::invalid_argument("case '" + text + "': unknown stencil " + st);
  std::vector<int> n;
  for (const std::string& s : split(text.substr(colon + 1), 'x')) n.push_back(std::stoi(s));
  const bool is3d = c.stencil == lbm::Stencil::D3Q19;
  if (n.size() == 1) n.assign(is3d ? 3 : 2, n[0]);
  if (n.size() != (is3d ? 3u : 2u))
    throw std::invalid_argument("case '" + text + "': give " + (is3d ? "3" : "2") + " sizes");
  c.nx = n[0];
  c.ny = n[1];
  c.nz = is3d ? n[2] : 1;
  return c;
}

}  // namespace bench

#include "xdmf_index.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace lbm::io {
namespace {

// The shortest of %.15g, %.16g, %.17g that reads back as the same double:
// exact, and "2e-05" rather than "2.0000000000000002e-05".
std::string exact(double v) {
  char buffer[32];
  for (int digits = 15; digits < 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) return buffer;
  }
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// XDMF's NumberType and Precision of a storage type.
const char* number_type(Storage s) {
  switch (s) {
    case Storage::Float64:
    case Storage::Float32: return "NumberType=\"Float\"";
    case Storage::UInt8: return "NumberType=\"UChar\"";
    case Storage::Int32: return "NumberType=\"Int\"";
  }
  return "";
}
int precision(Storage s) {
  switch (s) {
    case Storage::Float64: return 8;
    case Storage::Float32:
    case Storage::Int32: return 4;
    case Storage::UInt8: return 1;
  }
  return 0;
}

// XDMF lists mesh values slowest index first: z, y, x.
std::string zyx(const std::array<double, 3>& v) {
  return exact(v[2]) + " " + exact(v[1]) + " " + exact(v[0]);
}

}  // namespace

std::string xdmf_text(const std::array<int, 3>& n, const Geometry& geometry,
                      const std::vector<DatasetSpec>& datasets, const std::vector<IndexedStep>& steps) {
  const std::string cells = std::to_string(n[2]) + " " + std::to_string(n[1]) + " " + std::to_string(n[0]);
  const std::string nodes =
      std::to_string(n[2] + 1) + " " + std::to_string(n[1] + 1) + " " + std::to_string(n[0] + 1);

  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"2.0\">\n"
    << " <Domain>\n"
    << "  <Grid Name=\"fluid\" GridType=\"Collection\" CollectionType=\"Temporal\">\n"
    << "   <Information Name=\"length_units\" Value=\"" << geometry.units << "\"/>\n"
    << "   <Information Name=\"time_units\" Value=\"" << geometry.time_units << "\"/>\n";
  for (const IndexedStep& s : steps) {
    const std::string file = escaped(s.file);
    x << "   <Grid Name=\"step_" << s.step << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << exact(s.time) << "\"/>\n"
      << "    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << nodes << "\"/>\n"
      << "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << "     <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
      << zyx(geometry.origin) << "</DataItem>\n"
      << "     <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
      << zyx(geometry.spacing) << "</DataItem>\n"
      << "    </Geometry>\n";
    for (const DatasetSpec& d : datasets) {
      x << "    <Attribute Name=\"" << d.name << "\" AttributeType=\""
        << (d.components == 3 ? "Vector" : "Scalar") << "\" Center=\"Cell\">\n"
        << "     <Information Name=\"units\" Value=\"" << escaped(d.units) << "\"/>\n"
        << "     <DataItem Dimensions=\"" << cells << (d.components == 3 ? " 3" : "") << "\" "
        << number_type(d.storage) << " Precision=\"" << precision(d.storage)
        << "\" Format=\"HDF\">" << file << ":/" << d.name << "</DataItem>\n"
        << "    </Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n"
    << " </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

}  // namespace lbm::io

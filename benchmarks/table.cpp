#include "table.h"

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <stdexcept>

namespace bench {

void make_parent_dirs(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

Table::Table(std::vector<std::string> columns, const std::string& csv_path)
    : columns_(std::move(columns)) {
  for (const std::string& c : columns_) widths_.push_back(std::max<std::size_t>(c.size(), 8));
  if (csv_path.empty()) return;
  make_parent_dirs(csv_path);
  csv_.open(csv_path);
  if (!csv_) throw std::runtime_error("cannot write " + csv_path);
  for (std::size_t k = 0; k < columns_.size(); ++k) csv_ << (k ? "," : "") << columns_[k];
  csv_ << "\n" << std::flush;
}

void Table::add_row(const std::vector<std::string>& cells) {
  if (cells.size() != columns_.size())
    throw std::logic_error("table row has " + std::to_string(cells.size()) + " cells, expected " +
                           std::to_string(columns_.size()));
  if (!header_printed_) {
    for (std::size_t k = 0; k < columns_.size(); ++k)
      std::cout << (k ? " " : "") << std::setw(int(widths_[k])) << columns_[k];
    std::cout << "\n";
    header_printed_ = true;
  }
  for (std::size_t k = 0; k < cells.size(); ++k)
    std::cout << (k ? " " : "") << std::setw(int(widths_[k])) << cells[k];
  std::cout << std::endl;
  if (csv_.is_open()) {
    for (std::size_t k = 0; k < cells.size(); ++k) csv_ << (k ? "," : "") << cells[k];
    csv_ << "\n" << std::flush;
  }
}

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

std::string sci(double value, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, value);
  return buf;
}

}  // namespace bench

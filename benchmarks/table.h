// A results table that is printed row by row as the measurements finish
// (long runs show progress, an interrupted run keeps its rows) and written
// to a CSV file at the same time.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace bench {

class Table {
 public:
  // csv_path may be empty (stdout only); its parent folders are created.
  Table(std::vector<std::string> columns, const std::string& csv_path);
  void add_row(const std::vector<std::string>& cells);

 private:
  std::vector<std::string> columns_;
  std::vector<std::size_t> widths_;
  std::ofstream csv_;
  bool header_printed_ = false;
};

// Number formatting shared by the programs.
std::string fixed(double value, int decimals);
std::string sci(double value, int digits = 3);

// Creates the parent folders of a file path.
void make_parent_dirs(const std::string& path);

}  // namespace bench

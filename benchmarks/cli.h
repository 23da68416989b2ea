// Command-line options of the benchmark programs: "--name value" or
// "--name=value", with a default and a help line per option, so every size,
// step count, thread count and output path can be changed without
// recompiling (the full suite is rerun on a quiet machine).
//
//   bench::Options opt(argc, argv, "What this program measures.");
//   const long steps = opt.integer("steps", 1000, "time steps per run");
//   const std::string csv = opt.text("csv", "", "CSV output path");
//   opt.finish();  // --help prints the options and exits; unknown ones fail
#pragma once

#include <map>
#include <string>
#include <vector>

namespace bench {

class Options {
 public:
  Options(int argc, char** argv, std::string summary);

  std::string text(const std::string& name, const std::string& fallback, const std::string& help);
  long integer(const std::string& name, long fallback, const std::string& help);
  double real(const std::string& name, double fallback, const std::string& help);
  bool flag(const std::string& name, const std::string& help);  // present = true
  // Comma-separated lists, e.g. --threads 1,2.
  std::vector<std::string> words(const std::string& name, const std::string& fallback,
                                 const std::string& help);
  std::vector<long> integers(const std::string& name, const std::string& fallback,
                             const std::string& help);
  std::vector<double> reals(const std::string& name, const std::string& fallback,
                            const std::string& help);

  // Call after every option is declared: handles --help, rejects unknown names.
  void finish();

 private:
  const std::string* find(const std::string& name, const std::string& fallback,
                          const std::string& help);
  std::string program_;
  std::string summary_;
  std::map<std::string, std::string> given_;
  std::map<std::string, bool> used_;
  std::vector<std::string> usage_;
  bool help_ = false;
};

// Runs a program's body and turns an exception (a bad option value, a
// failed allocation) into a message and exit code 2.
int run_guarded(int (*body)(int, char**), int argc, char** argv);

std::vector<std::string> split(const std::string& list, char sep = ',');
std::string join(const std::vector<std::string>& words, const std::string& sep = ", ");

}  // namespace bench

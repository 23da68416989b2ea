#include "cli.h"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <sstream>

namespace bench {

std::vector<std::string> split(const std::string& list, char sep) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

int run_guarded(int (*body)(int, char**), int argc, char** argv) {
  try {
    return body(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << (argc > 0 ? argv[0] : "benchmark") << ": " << e.what() << "\n";
    return 2;
  }
}

std::string join(const std::vector<std::string>& words, const std::string& sep) {
  std::string out;
  for (std::size_t k = 0; k < words.size(); ++k) out += (k ? sep : "") + words[k];
  return out;
}

namespace {
[[noreturn]] void fail(const std::string& program, const std::string& message) {
  std::cerr << program << ": " << message << " (see --help)\n";
  std::exit(2);
}
}  // namespace

Options::Options(int argc, char** argv, std::string summary)
    : program_(argc > 0 ? argv[0] : "benchmark"), summary_(std::move(summary)) {
  for (int k = 1; k < argc; ++k) {
    std::string arg = argv[k];
    if (arg == "--help" || arg == "-h") {
      help_ = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0) fail(program_, "unexpected argument '" + arg + "'");
    arg = arg.substr(2);
    const auto eq = arg.find('=');
    if (eq != std::string::npos) {
      given_[arg.substr(0, eq)] = arg.substr(eq + 1);
    } else if (k + 1 < argc && std::string(argv[k + 1]).rfind("--", 0) != 0) {
      given_[arg] = argv[++k];
    } else {
      given_[arg] = "";  // a flag
    }
  }
}

const std::string* Options::find(const std::string& name, const std::string& fallback,
                                 const std::string& help) {
  usage_.push_back("  --" + name + (fallback.empty() ? "" : " (default " + fallback + ")") +
                   "\n      " + help);
  used_[name] = true;
  auto it = given_.find(name);
  return it == given_.end() ? nullptr : &it->second;
}

std::string Options::text(const std::string& name, const std::string& fallback,
                          const std::string& help) {
  const std::string* v = find(name, fallback, help);
  return v ? *v : fallback;
}

long Options::integer(const std::string& name, long fallback, const std::string& help) {
  const std::string* v = find(name, std::to_string(fallback), help);
  if (!v) return fallback;
  char* end = nullptr;
  const long x = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end) fail(program_, "--" + name + " needs an integer, got '" + *v + "'");
  return x;
}

double Options::real(const std::string& name, double fallback, const std::string& help) {
  std::ostringstream def;
  def << fallback;
  const std::string* v = find(name, def.str(), help);
  if (!v) return fallback;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  if (v->empty() || *end) fail(program_, "--" + name + " needs a number, got '" + *v + "'");
  return x;
}

bool Options::flag(const std::string& name, const std::string& help) {
  const std::string* v = find(name, "", help);
  if (v && !v->empty()) fail(program_, "--" + name + " takes no value");
  return v != nullptr;
}

std::vector<std::string> Options::words(const std::string& name, const std::string& fallback,
                                        const std::string& help) {
  return split(text(name, fallback, help));
}

std::vector<long> Options::integers(const std::string& name, const std::string& fallback,
                                    const std::string& help) {
  std::vector<long> out;
  for (const std::string& w : words(name, fallback, help)) {
    char* end = nullptr;
    out.push_back(std::strtol(w.c_str(), &end, 10));
    if (*end) fail(program_, "--" + name + " needs integers, got '" + w + "'");
  }
  return out;
}

std::vector<double> Options::reals(const std::string& name, const std::string& fallback,
                                   const std::string& help) {
  std::vector<double> out;
  for (const std::string& w : words(name, fallback, help)) {
    char* end = nullptr;
    out.push_back(std::strtod(w.c_str(), &end));
    if (*end) fail(program_, "--" + name + " needs numbers, got '" + w + "'");
  }
  return out;
}

void Options::finish() {
  if (help_) {
    std::cout << "usage: " << program_ << " [options]\n" << summary_ << "\n\noptions:\n";
    for (const std::string& u : usage_) std::cout << u << "\n";
    std::exit(0);
  }
  for (const auto& [name, value] : given_)
    if (!used_.count(name)) fail(program_, "unknown option --" + name);
}

}  // namespace bench

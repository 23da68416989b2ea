// The doc page's keyword table (fix_lbm_coupling/doc/fix_lb_mbb.md, the
// table under "Syntax") and the option parser agree: every keyword the
// parser accepts has a row, every row is a keyword the parser accepts, in
// the same order (the unknown-keyword error lists them in that order). The
// list is the one the parser checks every keyword against
// (lb_mbb_options.cpp), so a keyword the page documents but the parser
// refuses, or one the parser takes without a row, fails here.
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "check.h"
#include "lb_mbb_options.h"

using namespace lbdem_test;

namespace {

// The `keyword` of each row of the first table whose header starts with
// "| keyword |", up to the first line that is not a table row.
std::vector<std::string> doc_keywords(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string line;
  bool table = false;
  const std::regex row(R"(^\| `([A-Za-z_]+)` \|)");
  while (std::getline(in, line)) {
    if (!table) {
      table = line.rfind("| keyword |", 0) == 0;
      continue;
    }
    if (line.rfind("|", 0) != 0) break;
    std::smatch m;
    if (std::regex_search(line, m, row)) out.push_back(m[1]);
  }
  return out;
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

}  // namespace

int main() {
  const std::vector<std::string> doc = doc_keywords(LBDEM_DOC_PAGE);
  const std::vector<std::string> parser = lbdem::lb_mbb_keywords();
  std::printf("doc page:  %s\nparser:    %s\n", joined(doc).c_str(), joined(parser).c_str());
  check_true("the doc page's table has rows", !doc.empty());
  for (const std::string& k : parser) {
    bool found = false;
    for (const std::string& d : doc) found = found || d == k;
    check_true("keyword '" + k + "' has a row on the doc page", found);
  }
  for (const std::string& d : doc) {
    bool found = false;
    for (const std::string& k : parser) found = found || d == k;
    check_true("row '" + d + "' is a keyword of the parser", found);
  }
  check_true("the doc page and the parser list the keywords in the same order", doc == parser);

  return summary();
}

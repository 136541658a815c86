// support.hpp — helpers of the interop tests: running programs, reading FLD, comparing.
#ifndef BICOPTER_TESTS_INTEROP_SUPPORT_HPP
#define BICOPTER_TESTS_INTEROP_SUPPORT_HPP

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace interop_test {

struct Proc {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string temp_dir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("bicopter-interop-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p.string();
}

inline std::string quote(const std::string& s) {
  std::string r = "'";
  for (char c : s) {
    if (c == '\'')
      r += "'\\''";
    else
      r += c;
  }
  return r + "'";
}

/// Runs a shell command, capturing stdout and stderr.
inline Proc run(const std::string& command) {
  const std::string dir = temp_dir("run");
  const std::string out = dir + "/out", err = dir + "/err";
  const std::string full = command + " >" + quote(out) + " 2>" + quote(err);
  const int status = std::system(full.c_str());
  Proc r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// FLD rows as numbers; the header is returned separately. Comment and blank lines dropped.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

inline Table parse_table(const std::string& text) {
  Table t;
  std::istringstream in(text);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<std::string> tok;
    std::string w;
    while (ls >> w) tok.push_back(w);
    if (tok.empty()) continue;
    if (first) {
      first = false;
      char* end = nullptr;
      std::strtod(tok[0].c_str(), &end);
      if (*end != '\0') {
        t.header = tok;
        continue;
      }
    }
    std::vector<double> row;
    for (const auto& s : tok) row.push_back(std::strtod(s.c_str(), nullptr));
    t.rows.push_back(row);
  }
  return t;
}

/// Largest |a - b| over the given columns; nan must match nan (counted in nan_mismatches).
struct Diff {
  double max = 0;
  std::size_t nan_mismatches = 0, compared = 0, rows = 0;
  std::string where;
};

inline Diff compare(const Table& a, const Table& b, std::size_t first_col) {
  Diff d;
  d.rows = a.rows.size() < b.rows.size() ? a.rows.size() : b.rows.size();
  for (std::size_t r = 0; r < d.rows; ++r) {
    for (std::size_t c = first_col; c < a.rows[r].size() && c < b.rows[r].size(); ++c) {
      const double x = a.rows[r][c], y = b.rows[r][c];
      ++d.compared;
      if (std::isnan(x) || std::isnan(y)) {
        if (std::isnan(x) != std::isnan(y)) {
          ++d.nan_mismatches;
          d.where = "row " + std::to_string(r + 1) + " col " + std::to_string(c + 1);
        }
        continue;
      }
      if (std::isinf(x) || std::isinf(y)) {
        if (x != y) ++d.nan_mismatches;
        continue;
      }
      const double e = std::fabs(x - y);
      if (e > d.max) {
        d.max = e;
        d.where = "row " + std::to_string(r + 1) + " col " + std::to_string(c + 1);
      }
    }
  }
  return d;
}

}  // namespace interop_test

#endif  // BICOPTER_TESTS_INTEROP_SUPPORT_HPP

#pragma once
// Readers for the thesis tables transcribed into tests/data (Challstrom 1982, Appendices 1-3).
// Test support only: the files are the independent reference the tests compare against.

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace inertc::test {

/// One row of Appendix 1: a test adjustment of the Table 2 network.
struct Appendix1Row {
  int number = 0;
  std::string code;       ///< three-letter group code
  int df = 0;             ///< degrees of freedom
  double variance = 0.0;  ///< a-posteriori variance of unit weight, as printed (two decimals)
};

/// Lines of a data file without `#` comments and blank lines.
inline std::vector<std::string> data_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t") != std::string::npos) lines.push_back(line);
  }
  return lines;
}

inline std::vector<Appendix1Row> read_appendix1() {
  std::vector<Appendix1Row> rows;
  for (const std::string& line : data_lines(INERTC_TEST_DATA_DIR "/appendix1.txt")) {
    std::istringstream fields(line);
    Appendix1Row row;
    if (!(fields >> row.number >> row.code >> row.df >> row.variance))
      throw std::runtime_error("appendix1.txt: bad line: " + line);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace inertc::test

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

/// One printed F-test probability of Appendix 2 or 3, with the schemes it compares.
struct FTestCell {
  int table = 0;       ///< 1-3 within the appendix
  std::string fine;    ///< group code of the fine adjustment, e.g. "AAA"
  std::string coarse;  ///< group code of the coarse adjustment (a constraint of the fine), "BAA"
  double probability = 0.0;    ///< as printed
  bool parenthesized = false;  ///< printed in parentheses
  int row = 0;                 ///< 1-12
  int column = 0;              ///< 1-6
};

/// Fills the '-' of a row pattern ("A--") from a column pattern ("-AA"): "AAA".
inline std::string fill_pattern(const std::string& row, const std::string& column) {
  if (row.size() != 3 || column.size() != 3) throw std::runtime_error("bad pattern " + row);
  std::string code = row;
  for (std::size_t g = 0; g < 3; ++g) {
    if ((row[g] == '-') == (column[g] == '-'))
      throw std::runtime_error("patterns do not complement: " + row + " " + column);
    if (row[g] == '-') code[g] = column[g];
  }
  return code;
}

/// Reads tests/data/appendix2.txt or appendix3.txt (format in the files' header).
inline std::vector<FTestCell> read_ftest_appendix(const std::string& file) {
  std::vector<FTestCell> cells;
  int table = 0;
  int row = 0;
  std::vector<std::string> columns;
  for (const std::string& line : data_lines(INERTC_TEST_DATA_DIR "/" + file)) {
    std::istringstream fields(line);
    std::string first;
    fields >> first;
    if (first == "table") {
      fields >> table;
      row = 0;
      columns.clear();
    } else if (first == "columns") {
      for (std::string c; fields >> c;) columns.push_back(c);
    } else {
      std::string coarse;
      fields >> coarse;
      ++row;
      int column = 0;
      for (std::string value; fields >> value;) {
        if (column >= static_cast<int>(columns.size()))
          throw std::runtime_error(file + ": too many values: " + line);
        FTestCell cell;
        cell.table = table;
        cell.parenthesized = value.front() == '(';
        if (cell.parenthesized) value = value.substr(1, value.size() - 2);
        cell.probability = std::stod(value);
        cell.fine = fill_pattern(first, columns[column]);
        cell.coarse = fill_pattern(coarse, columns[column]);
        cell.row = row;
        cell.column = ++column;
        cells.push_back(cell);
      }
      if (column != static_cast<int>(columns.size()))
        throw std::runtime_error(file + ": too few values: " + line);
    }
  }
  return cells;
}

}  // namespace inertc::test

#include "inertc/study/f_test_tables.hpp"

#include <array>
#include <map>
#include <string_view>
#include <utility>

#include "inertc/deck/observation_model.hpp"

namespace inertc {

namespace {

// The twelve comparisons of Figure 2, in the thesis' order (fine, coarse).
constexpr std::array<std::pair<char, char>, 12> kFigure2{{{'A', 'B'},
                                                          {'A', 'C'},
                                                          {'A', 'D'},
                                                          {'A', 'E'},
                                                          {'A', 'F'},
                                                          {'B', 'D'},
                                                          {'B', 'F'},
                                                          {'C', 'D'},
                                                          {'C', 'E'},
                                                          {'C', 'F'},
                                                          {'D', 'F'},
                                                          {'E', 'F'}}};

constexpr std::string_view kGroupLetters = "ABCDEF";

// Which of the three groups a table varies (the rest are its columns).
using VariedGroups = std::array<bool, 3>;

// The group code of a cell: `varied_letter` in the groups the table varies, the column's
// `fixed_letter` in the others.
std::string fill(const VariedGroups& varied, char varied_letter, char fixed_letter) {
  std::string code(3, ' ');
  for (int g = 0; g < 3; ++g) code[g] = varied[g] ? varied_letter : fixed_letter;
  return code;
}

// A heading as the appendices print it: `letter` in the varied groups (the rows') or in the
// fixed ones (the columns'), '-' in the rest.
std::string pattern(const VariedGroups& varied, char letter, bool varied_part) {
  std::string code(3, '-');
  for (int g = 0; g < 3; ++g)
    if (varied[g] == varied_part) code[g] = letter;
  return code;
}

std::string group_title(const VariedGroups& varied) {
  std::string cats;
  std::string groups;
  for (int c = 0; c < kCategories; ++c) {
    if (!varied[kGroupOfCategory[c]]) continue;
    cats += cats.empty() ? "" : " ";
    cats += system_parameter_name(c);
  }
  for (int g = 0; g < 3; ++g) {
    if (!varied[g]) continue;
    groups += groups.empty() ? "GROUP " : " AND GROUP ";
    groups += std::to_string(g + 1);
  }
  return cats + " - " + groups;
}

// The rows of a study and its F-tests, looked up by what a cell names.
struct CellLookup {
  const std::vector<StudyRow>& rows;
  const NestingTest& nested;
  std::map<std::string, std::size_t> by_code;  // group-code rows that did not fail
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> by_pair;  // (fine, coarse) -> test

  CellLookup(const std::vector<StudyRow>& study_rows,
             const std::vector<StudyComparison>& comparisons, const NestingTest& nesting)
      : rows(study_rows), nested(nesting) {
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (rows[i].scheme.is_group_code() && !rows[i].failed) by_code.emplace(rows[i].code, i);
    for (std::size_t k = 0; k < comparisons.size(); ++k)
      by_pair.emplace(std::pair{comparisons[k].fine, comparisons[k].coarse}, k);
  }
};

FTestCell make_cell(const CellLookup& study, std::string fine, std::string coarse) {
  FTestCell cell;
  cell.fine = std::move(fine);
  cell.coarse = std::move(coarse);
  const auto f = study.by_code.find(cell.fine);
  const auto c = study.by_code.find(cell.coarse);
  if (f == study.by_code.end() || c == study.by_code.end()) {
    cell.status = FTestCell::Status::Missing;
  } else if (const auto k = study.by_pair.find({f->second, c->second}); k != study.by_pair.end()) {
    cell.status = FTestCell::Status::Tested;
    cell.comparison = k->second;
  } else if (study.nested(c->second, f->second) &&
             study.rows[c->second].degrees_of_freedom == study.rows[f->second].degrees_of_freedom) {
    cell.status = FTestCell::Status::Equivalent;
  } else {
    cell.status = FTestCell::Status::NotNested;
  }
  return cell;
}

FTestTable make_table(int appendix, int number, const VariedGroups& varied,
                      const CellLookup& study) {
  FTestTable table;
  table.appendix = appendix;
  table.number = number;
  table.title = group_title(varied);
  for (char fixed : kGroupLetters) table.columns.push_back(pattern(varied, fixed, false));
  for (const auto& [fine_letter, coarse_letter] : kFigure2) {
    table.rows.push_back(pattern(varied, fine_letter, true) + " : " +
                         pattern(varied, coarse_letter, true));
    std::vector<FTestCell> line;
    for (char fixed : kGroupLetters)
      line.push_back(
          make_cell(study, fill(varied, fine_letter, fixed), fill(varied, coarse_letter, fixed)));
    table.cells.push_back(std::move(line));
  }
  return table;
}

}  // namespace

std::vector<FTestTable> appendix_tables(const std::vector<StudyRow>& rows,
                                        const std::vector<StudyComparison>& comparisons,
                                        const NestingTest& nested) {
  const CellLookup study(rows, comparisons, nested);
  std::vector<FTestTable> tables;
  const std::array<VariedGroups, 3> one{
      {{true, false, false}, {false, true, false}, {false, false, true}}};
  const std::array<VariedGroups, 3> two{
      {{true, true, false}, {true, false, true}, {false, true, true}}};
  for (int t = 0; t < 3; ++t) tables.push_back(make_table(2, t + 1, one[t], study));
  for (int t = 0; t < 3; ++t) tables.push_back(make_table(3, t + 1, two[t], study));
  return tables;
}

}  // namespace inertc

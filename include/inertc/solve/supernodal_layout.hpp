#pragma once
/// \file supernodal_layout.hpp
/// Where the entries of a supernodal Cholesky factor lie: CHOLMOD's supernodal storage of L
/// for P N P', read by original unknown. The selected inverse (selected_inverse.hpp) keeps its
/// values in this layout, and the solver (solver.hpp) asks it which pairs of unknowns the
/// factor's pattern misses and where a column's diagonal is.

#include <optional>
#include <vector>

#include "inertc/solve/ordering.hpp"

namespace inertc {

/// A non-owning view of a supernodal Cholesky factor L of P N P' in CHOLMOD's layout:
/// supernode s holds columns super[s] .. super[s+1]-1; its row indices are
/// rows[row_starts[s] .. row_starts[s+1]) (its own columns first, in order), and its values a
/// dense column-major block of those rows by its columns from values[value_starts[s]]. After
/// the symbolic analysis alone, values is null.
struct SupernodalFactor {
  int size = 0;
  int supernodes = 0;
  const int* super = nullptr;         ///< supernodes + 1
  const int* row_starts = nullptr;    ///< supernodes + 1
  const int* value_starts = nullptr;  ///< supernodes + 1
  const int* rows = nullptr;
  const double* values = nullptr;
};

/// The pattern of a supernodal factor, owned, with the maps from original unknowns to it and
/// where each supernode's values start (known from the symbolic analysis, before the values).
class SupernodalLayout {
 public:
  /// Where entry (i, j) of L + L' is kept: in supernode `supernode`, column `column` of its
  /// block (0-based within the supernode) and row `row` of its row list.
  struct Location {
    int supernode = 0;
    int column = 0;
    int row = 0;
  };

  SupernodalLayout() = default;
  /// \param factor the pattern and the value starts (the values are not read);
  /// \param permutation CHOLMOD's perm: row k of P N P' is row perm[k] of N.
  /// Throws std::logic_error when their sizes differ.
  SupernodalLayout(const SupernodalFactor& factor, Permutation permutation);

  [[nodiscard]] int size() const { return static_cast<int>(perm_.size()); }
  [[nodiscard]] int supernodes() const { return static_cast<int>(super_.size()) - 1; }

  /// The place of (i, j), original unknowns, in L + L' (either order); nothing when the
  /// pattern has no entry there.
  [[nodiscard]] std::optional<Location> locate(int i, int j) const;
  /// Whether original unknowns i and j lie in one tree of the elimination forest, i.e. in one
  /// connected component of the graph of N. Between components N and N^-1 are exactly zero.
  [[nodiscard]] bool connected(int i, int j) const;

  /// Columns of supernode s: first_column(s) .. first_column(s + 1) - 1 (permuted order).
  [[nodiscard]] int first_column(int s) const { return super_[s]; }
  /// The row list of supernode s, its own columns first, and its length.
  [[nodiscard]] const int* rows_of(int s) const { return rows_.data() + row_starts_[s]; }
  [[nodiscard]] int row_count(int s) const { return row_starts_[s + 1] - row_starts_[s]; }
  /// The supernode that holds column c of L (permuted order).
  [[nodiscard]] int supernode_of(int c) const { return supernode_of_[c]; }
  /// Where supernode s's block of values starts in the factor's values, and how many values
  /// the factor holds.
  [[nodiscard]] int value_start(int s) const { return value_starts_[s]; }
  [[nodiscard]] int value_count() const { return value_starts_.back(); }
  /// The index in the factor's values of the entry at `at` (column-major blocks).
  [[nodiscard]] std::size_t value_index(const Location& at) const {
    return static_cast<std::size_t>(value_starts_[at.supernode]) +
           static_cast<std::size_t>(at.column) * static_cast<std::size_t>(row_count(at.supernode)) +
           static_cast<std::size_t>(at.row);
  }
  /// The permuted position of original unknown i, and the original unknown at position k.
  [[nodiscard]] int position(int i) const { return position_[i]; }
  [[nodiscard]] const Permutation& permutation() const { return perm_; }

 private:
  std::vector<int> super_;
  std::vector<int> row_starts_;
  std::vector<int> rows_;
  std::vector<int> value_starts_;
  std::vector<int> supernode_of_;  ///< supernode of each column of L
  std::vector<int> root_;          ///< root supernode of each supernode's elimination tree
  Permutation perm_;
  std::vector<int> position_;  ///< inverse of perm_
};

}  // namespace inertc

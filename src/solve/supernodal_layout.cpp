#include "inertc/solve/supernodal_layout.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace inertc {

SupernodalLayout::SupernodalLayout(const SupernodalFactor& factor, Permutation permutation)
    : super_(factor.super, factor.super + factor.supernodes + 1),
      row_starts_(factor.row_starts, factor.row_starts + factor.supernodes + 1),
      rows_(factor.rows, factor.rows + factor.row_starts[factor.supernodes]),
      value_starts_(factor.value_starts, factor.value_starts + factor.supernodes + 1),
      supernode_of_(static_cast<std::size_t>(factor.size)),
      root_(static_cast<std::size_t>(factor.supernodes)),
      perm_(std::move(permutation)),
      position_(perm_.size()) {
  if (static_cast<int>(perm_.size()) != factor.size)
    throw std::logic_error("permutation of the wrong size");
  for (std::size_t k = 0; k < perm_.size(); ++k) position_[perm_[k]] = static_cast<int>(k);
  for (int s = 0; s < factor.supernodes; ++s)
    for (int c = super_[s]; c < super_[s + 1]; ++c) supernode_of_[c] = s;
  // The root of each supernode's tree: its parent is the supernode of its first row below its
  // own columns, always a later one.
  for (int s = factor.supernodes - 1; s >= 0; --s) {
    const int below = row_starts_[s] + super_[s + 1] - super_[s];
    root_[s] = below < row_starts_[s + 1] ? root_[supernode_of_[rows_[below]]] : s;
  }
}

std::optional<SupernodalLayout::Location> SupernodalLayout::locate(int i, int j) const {
  int a = position_[i];
  int b = position_[j];
  if (a < b) std::swap(a, b);
  const int k = supernode_of_[b];
  const int* begin = rows_of(k);
  const int* end = begin + row_count(k);
  const int* it = std::lower_bound(begin + (b - super_[k]), end, a);
  if (it == end || *it != a) return std::nullopt;
  return Location{k, b - super_[k], static_cast<int>(it - begin)};
}

bool SupernodalLayout::connected(int i, int j) const {
  return root_[supernode_of_[position_[i]]] == root_[supernode_of_[position_[j]]];
}

}  // namespace inertc

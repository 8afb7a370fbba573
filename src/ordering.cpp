#include "inertc/ordering.hpp"

#include <numeric>

namespace inertc {

Ordering cholmod_amd_ordering() {
  return {"AMD", [](const SparsityPattern&) -> std::optional<Permutation> { return {}; }};
}

Ordering natural_ordering() {
  return {"NATURAL", [](const SparsityPattern& pattern) -> std::optional<Permutation> {
            Permutation perm(static_cast<std::size_t>(pattern.size));
            std::iota(perm.begin(), perm.end(), 0);
            return perm;
          }};
}

Ordering ordering_for(OrderingMethod method) {
  switch (method) {
    case OrderingMethod::Natural:
      return natural_ordering();
    case OrderingMethod::Amd:
      return cholmod_amd_ordering();
    case OrderingMethod::Banker:
    case OrderingMethod::ReverseCuthillMcKee: {
      Ordering amd = cholmod_amd_ordering();
      amd.name = "AMD (" + to_string(method) + " not yet implemented)";
      return amd;
    }
  }
  return cholmod_amd_ordering();
}

}  // namespace inertc

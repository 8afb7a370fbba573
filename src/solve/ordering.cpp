#include "inertc/solve/ordering.hpp"

#include <numeric>

#include "inertc/solve/profile_ordering.hpp"

namespace inertc {

UnknownGraph graph_of(const SparsityPattern& pattern) {
  return UnknownGraph::from_compressed_columns(pattern.size, pattern.column_starts,
                                               pattern.row_indices);
}

Ordering cholmod_amd_ordering() {
  return {"AMD",
          [](const UnknownGraph&) -> std::optional<Permutation> { return {}; },
          CholmodOrdering::Amd,
          {}};
}

Ordering cholmod_metis_ordering() {
  return {"METIS",
          [](const UnknownGraph&) -> std::optional<Permutation> { return {}; },
          CholmodOrdering::Metis,
          {}};
}

Ordering natural_ordering() {
  return {"NATURAL",
          [](const UnknownGraph& graph) -> std::optional<Permutation> {
            return natural_ordering(graph.size());
          },
          CholmodOrdering::Amd,
          {}};
}

Ordering banker_profile_ordering() {
  return {"BANKER",
          [](const UnknownGraph& graph) -> std::optional<Permutation> {
            return banker_ordering(graph);
          },
          CholmodOrdering::Amd,
          {}};
}

Ordering rcm_profile_ordering() {
  return {"RCM",
          [](const UnknownGraph& graph) -> std::optional<Permutation> {
            return reverse_cuthill_mckee_ordering(graph);
          },
          CholmodOrdering::Amd,
          {}};
}

Ordering automatic_ordering() {
  Ordering automatic{"AUTO",
                     [](const UnknownGraph&) -> std::optional<Permutation> { return {}; },
                     CholmodOrdering::Amd,
                     {}};
  automatic.candidates = {cholmod_amd_ordering(), cholmod_metis_ordering(),
                          banker_profile_ordering()};
  return automatic;
}

Ordering ordering_for(OrderingMethod method) {
  switch (method) {
    case OrderingMethod::Natural:
      return natural_ordering();
    case OrderingMethod::Amd:
      return cholmod_amd_ordering();
    case OrderingMethod::Banker:
      return banker_profile_ordering();
    case OrderingMethod::ReverseCuthillMcKee:
      return rcm_profile_ordering();
    case OrderingMethod::Metis:
      return cholmod_metis_ordering();
    case OrderingMethod::Auto:
      return automatic_ordering();
  }
  return cholmod_amd_ordering();
}

}  // namespace inertc

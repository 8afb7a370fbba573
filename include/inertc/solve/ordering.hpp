#pragma once
/// \file ordering.hpp
/// The permutation of the unknowns fed to the Cholesky factorisation (thesis §4.1: INERTC
/// used Snay's Banker's algorithm to reduce storage). An ordering looks at the sparsity
/// pattern of the normal matrix and either returns a permutation, which CHOLMOD factors as
/// given (no postordering), or leaves the choice to one of CHOLMOD's own fill-reducing
/// orderings (AMD, METIS). Orderings change the cost of the factorisation, never the solution.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "inertc/deck/options.hpp"
#include "inertc/solve/unknown_graph.hpp"

namespace inertc {

/// The pattern of a symmetric matrix: its upper triangle, diagonal included, compressed by
/// columns (row indices sorted within each column).
struct SparsityPattern {
  int size = 0;
  std::vector<int> column_starts;  ///< size + 1 entries
  std::vector<int> row_indices;
};

/// perm[k] = the original unknown that is eliminated k-th (CHOLMOD's convention: the
/// factorised matrix is P N P' with row k of P N P' = row perm[k] of N).
using Permutation = std::vector<int>;

/// CHOLMOD's own orderings, used when an ordering returns no permutation. Both are
/// postordered by CHOLMOD (the elimination tree's postorder, which keeps the fill).
enum class CholmodOrdering {
  Amd,    ///< approximate minimum degree
  Metis,  ///< METIS nested dissection (Debian's CHOLMOD is built with METIS)
};

/// The graph of the unknowns (unknown_graph.hpp) whose adjacency is `pattern`.
[[nodiscard]] UnknownGraph graph_of(const SparsityPattern& pattern);

/// An ordering strategy: a name for the listing and the function that computes it from the
/// graph of the normal matrix (built once per analysis, however many orderings look at it).
/// Nothing returned means "let CHOLMOD choose" with `cholmod`.
///
/// An ordering with `candidates` (ORDER=AUTO) is a choice: each candidate is analysed and the
/// factorisation uses the one whose factor takes the fewest floating-point operations (the
/// fewest non-zeros on a tie). Operations rather than non-zeros, because the time of the
/// factorisation and of the selected inverse grows with them; the memory, with the non-zeros,
/// is reported beside them. Its own `permute` is then not used.
struct Ordering {
  std::string name;
  std::function<std::optional<Permutation>(const UnknownGraph&)> permute;
  CholmodOrdering cholmod = CholmodOrdering::Amd;
  std::vector<Ordering> candidates;
};

/// CHOLMOD's approximate minimum degree ordering (with its postordering).
[[nodiscard]] Ordering cholmod_amd_ordering();
/// CHOLMOD's METIS nested dissection ordering (with its postordering).
[[nodiscard]] Ordering cholmod_metis_ordering();
/// The unknowns in their own order (station coordinates, then parameters).
[[nodiscard]] Ordering natural_ordering();
/// banker_ordering (profile_ordering.hpp) of the pattern's graph.
[[nodiscard]] Ordering banker_profile_ordering();
/// reverse_cuthill_mckee_ordering (profile_ordering.hpp) of the pattern's graph.
[[nodiscard]] Ordering rcm_profile_ordering();
/// ORDER=AUTO: the cheapest factor of AMD, METIS and Banker's (the thesis' ordering, whose
/// profile section 3 prints beside the one taken).
[[nodiscard]] Ordering automatic_ordering();
/// The ordering an `ORDER=` option asks for; its name is the option's card spelling.
[[nodiscard]] Ordering ordering_for(OrderingMethod method);

}  // namespace inertc

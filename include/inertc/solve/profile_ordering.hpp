#pragma once
/// \file profile_ordering.hpp
/// Orderings of the unknowns that reduce the profile (envelope) of the normal matrix, and the
/// profile statistics by which they are judged (thesis §4.1: INERTC reordered the unknowns with
/// Snay's 1976 "Banker's algorithm" to reduce storage). Pure functions of the graph of the
/// unknowns; they never change the solution, only the cost of storing and factoring N.
///
/// Permutation convention (CHOLMOD's): `perm[k]` is the original index of the unknown
/// numbered k-th, i.e. row k of the permuted matrix P N P' is row perm[k] of N. Its inverse
/// `pos = inverse(perm)` gives the new number of each original unknown: pos[perm[k]] == k.
///
/// Profile: with f_i the column of the first non-zero in row i of the lower triangle of
/// P N P' (diagonal included, so f_i <= i), profile = sum over rows of (i - f_i) and
/// half-bandwidth = max over rows of (i - f_i). Profile + n is the number of entries a
/// row-profile (skyline) store of the lower triangle holds.
///
/// Every ordering here orders each connected component separately, as one contiguous block,
/// the blocks in increasing order of their smallest unknown index. Ties are broken by
/// smallest original index wherever not stated otherwise, so results are deterministic.

#include <cstdint>
#include <span>
#include <vector>

#include "inertc/solve/ordering.hpp"
#include "inertc/solve/unknown_graph.hpp"

namespace inertc {

/// True when `perm` holds each of 0..perm.size()-1 exactly once.
[[nodiscard]] bool is_permutation(std::span<const int> perm);
/// The inverse permutation: result[perm[k]] = k. Throws std::invalid_argument if `perm` is
/// not a permutation.
[[nodiscard]] Permutation inverse(std::span<const int> perm);

/// Profile of the permuted normal matrix (file comment), in matrix entries.
/// Throws std::invalid_argument unless `perm` is a permutation of graph.size() unknowns.
[[nodiscard]] std::int64_t profile(const UnknownGraph& graph, std::span<const int> perm);
/// Half-bandwidth of the permuted normal matrix, max (i - f_i); 0 for no unknowns.
/// Throws std::invalid_argument unless `perm` is a permutation of graph.size() unknowns.
[[nodiscard]] int half_bandwidth(const UnknownGraph& graph, std::span<const int> perm);
/// Structural non-zeros of the lower triangle, diagonal included (n + edges); the same for
/// every ordering, the lower bound of any profile store.
[[nodiscard]] std::int64_t lower_nonzeros(const UnknownGraph& graph);

/// A pseudo-peripheral node of one connected component, by George and Liu's level-structure
/// algorithm ("An implementation of a pseudoperipheral node finder", ACM TOMS 5, 1979):
/// r := a node of minimum degree of the component; then repeatedly take x := a node of
/// minimum degree in the last level of the level structure rooted at r, and while the
/// eccentricity of x (number of levels - 1 of its rooted level structure) exceeds that of r,
/// set r := x. Returns r, the last root whose eccentricity grew. All "minimum degree" choices
/// break ties by smallest index.
/// \param component the nodes of one connected component (e.g. from UnknownGraph::components)
/// Throws std::invalid_argument when `component` is empty or names a node outside the graph.
[[nodiscard]] int pseudo_peripheral_node(const UnknownGraph& graph, std::span<const int> component);

/// Snay's Banker's algorithm (NOAA TM NOS NGS-4, 1976) as inertc defines it; the memorandum is
/// not available, so these are our rules, a greedy front minimisation of the King/Levy family
/// whose candidates reach one step beyond the front (as Sloan's "preactive" nodes do):
///  - components are numbered one after another, in increasing order of their smallest index;
///  - within a component, the first node numbered is pseudo_peripheral_node(component);
///  - the front is the set of unnumbered nodes adjacent to a numbered node; a node is
///    "outside" when it is neither numbered nor in the front;
///  - the candidates are the front and the outside nodes adjacent to a front node (when there
///    are none the component is finished);
///  - the "loan" of a candidate c is the number of its outside neighbours (the nodes numbering
///    c brings into the front) and its "net loan" is the loan less 1 when c is itself in the
///    front (numbering it repays that place): the change of the front's size;
///  - at each step the candidate of smallest net loan is numbered; ties go to a front node
///    before an outside one, then to the smaller distance (edges) from the component's first
///    node, then to the smaller degree (in the whole graph), then to the smaller index;
///  - the order is not reversed (King does not reverse; NGS ADJUST does);
///  - the same greedy numbering is also made with the front alone as candidates (King's
///    rule, same priority); the result is the numbering of smaller profile, the bordered one
///    on equal profiles. So Banker's is never worse than the front-only rule.
/// Why: the profile equals the sum, over the steps, of the size of the front after the step
/// (row i counts once for every step k with f_i <= k < i, the steps during which it is in the
/// front), which is exactly what the greedy rule keeps small. Why beyond the front: in the
/// normal matrix of eq. 3.2 the system parameters of a leg are adjacent to every coordinate of
/// its line (hubs). A front-only rule numbers a line's coordinates first, and then every hub of
/// that line waits in the front while the whole line is numbered (such a rule's profile was
/// above RCM's on the Arizona decks). Letting a hub that brings few new nodes be numbered
/// as soon as it borders the front numbers the hubs before the coordinates they share, and
/// the coordinates enter the front once instead of carrying the hubs. On the Arizona normal
/// matrices its profile is then well below RCM's (tests/unit/test_ordering_adjustment.cpp
/// checks that it is never above; tests/bench/bench_ordering.cpp gives the figures).
/// Where it is worse: a scheme with one parameter set for all legs (FFF: 9 hubs adjacent to
/// nearly every coordinate), where the best order numbers the few hubs last, and a greedy rule
/// that starts from a peripheral coordinate pulls the hubs into the front at the first step.
/// And on the grid course (simulator.hpp), about twice RCM's: every line's 18 parameters touch
/// all the coordinates of the line and every station joins a row line to a column line, so
/// the parameters of all lines enter the front within the first sweep whatever the order,
/// and the one-step loan misleads (a hub that brings a whole line looks costly, a coordinate
/// that brings its crossing line's 18 hubs looks cheap). No profile ordering does well there;
/// CHOLMOD's AMD or METIS are the orderings to use for such networks.
/// Cost: O(E log n) for E edges.
[[nodiscard]] Permutation banker_ordering(const UnknownGraph& graph);

/// Reverse Cuthill-McKee: Boost.Graph's cuthill_mckee_ordering (breadth-first search that
/// visits the newly reached neighbours of each node in increasing degree, ties by smallest
/// index), started at pseudo_peripheral_node of each component, the order within each
/// component reversed; the components keep their order.
[[nodiscard]] Permutation reverse_cuthill_mckee_ordering(const UnknownGraph& graph);

/// The identity 0, 1, ..., n-1. Throws std::invalid_argument for negative n.
[[nodiscard]] Permutation natural_ordering(int n);

}  // namespace inertc

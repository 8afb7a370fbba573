#include "inertc/study/study_context.hpp"

namespace inertc {

StudyContext study_context(const Deck& deck) {
  StudyContext context;
  context.ordering = ordering_for(OrderingMethod::Amd);
  context.lines = directly_connected_lines(deck.network);
  return context;
}

}  // namespace inertc

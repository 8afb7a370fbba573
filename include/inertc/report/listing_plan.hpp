#pragma once
/// \file listing_plan.hpp
/// The survey plan's section of the listing (`inertc --plan`, docs/LISTING.md).

#include "inertc/deck/deck.hpp"
#include "inertc/report/listing.hpp"

namespace inertc {

struct AccuracyAnalysis;  // accuracy.hpp
struct SurveyPlan;        // survey_plan.hpp

/// The plan: the design's propagated minimum ratio and FGCC class, the simulated surveys
/// (variance of unit weight, chi-square verdicts, minimum ratios by shifts) and, per FGCC order
/// and class, the probability the design predicts and the share of simulations that reached it.
void write_survey_plan(Listing& listing, const Deck& deck, const AccuracyAnalysis& design,
                       const SurveyPlan& plan);

}  // namespace inertc

#include "inertc/quality/data_snooping.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <unordered_map>

#include "inertc/solve/threads.hpp"

namespace inertc {

CleanedSummary summary_of(const AdjustmentResult& r) {
  return {r.degrees_of_freedom, r.vtpv, r.variance_of_unit_weight, r.chi_square};
}

Deck without_reading(const Deck& deck, ReadingRef ref) {
  return without_readings(deck, {ref});
}

Deck without_readings(const Deck& deck, std::vector<ReadingRef> refs) {
  // Removed last first, so that the indices of the others in their legs still hold.
  std::sort(refs.begin(), refs.end(), [](const ReadingRef& a, const ReadingRef& b) {
    return a.leg != b.leg ? a.leg > b.leg : a.reading > b.reading;
  });
  refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
  Deck out = deck;
  for (const ReadingRef& ref : refs) {
    auto& readings = out.network.legs.at(ref.leg).readings;
    readings.erase(readings.begin() + static_cast<std::ptrdiff_t>(ref.reading));
  }
  return out;
}

namespace {

// The most significant rejected reading: largest T_q, the earlier card on a tie.
const ReadingTest* most_significant(const ReadingTests& tests) {
  const ReadingTest* best = nullptr;
  for (const ReadingTest& t : tests.readings)
    if (t.testable && t.rejected &&
        (!best || t.statistic > best->statistic ||
         (t.statistic == best->statistic && t.line < best->line)))
      best = &t;
  return best;
}

// How a round adjusts the deck without one more reading: from the solution with it (a
// reading's removal moves the solution by about its blunder, so one iteration and the final
// linearisation instead of the three or four from the preliminary values), with the ordering
// the first adjustment took (the pattern of N barely changes: ORDER=AUTO's comparison of its
// candidates is not repeated) and without section 3's profile figures, which a round does not
// print. The values it gives are those of a full adjustment to within CONVERGE.
AdjustmentOptions round_options(const AdjustmentResult& previous) {
  AdjustmentOptions options;
  if (const auto taken = ordering_method_named(previous.ordering_report.method))
    options.ordering = ordering_for(*taken);
  options.ordering_figures = false;
  options.start = previous.values;
  return options;
}

// The most nonlinearity (RemovalUpdate::Prediction) a round's update may have (see snoop()).
constexpr double kUpdateNonlinearity = 1e-4;

// The largest distance in metres on the ground between the station coordinates of two
// solutions (CONVERGE's measure, with the meridian and parallel radii at each latitude).
double largest_shift(const Deck& deck, const AdjustmentResult& result, const Eigen::VectorXd& a,
                     const Eigen::VectorXd& b) {
  double largest = 0.0;
  for (int k = 0; k < result.unknowns.station_unknowns(); ++k)
    largest = std::max(largest, std::abs(a[k] - b[k]) * station_metres(deck, result, k));
  return largest;
}

bool same_unknowns(const UnknownIndex& a, const UnknownIndex& b) {
  if (a.size() != b.size() || a.station_unknowns() != b.station_unknowns()) return false;
  for (int k = 0; k < a.size(); ++k) {
    const Unknown& x = a[k];
    const Unknown& y = b[k];
    if (x.kind != y.kind || x.station != y.station || x.component != y.component ||
        x.category != y.category || x.number != y.number)
      return false;
  }
  return true;
}

// Whether two observations (with their weights) are the same row of A'PA: the same quantity,
// observed alike; their indices within the leg may differ, since readings before them went.
bool same_row(const Observation& a, double wa, const Observation& b, double wb) {
  return a.kind == b.kind && a.component == b.component && a.leg == b.leg &&
         a.station_from == b.station_from && a.station_to == b.station_to && a.t_from == b.t_from &&
         a.t_to == b.t_to && a.parameters == b.parameters && a.unknown == b.unknown &&
         a.observed == b.observed && a.sd == b.sd && a.metres_per_unit == b.metres_per_unit &&
         a.model == b.model && wa == wb;
}

// Calls work(i) for i in [0, count), on the processor's threads when there are enough readings
// to be worth them (a snooping round of a 70 x 70 grid tests 19,600).
template <typename Work>
void for_each_reading(std::size_t count, Work&& work) {
  constexpr std::size_t kPerThread = 1000;
  const std::size_t threads =
      std::min<std::size_t>({available_threads(), std::max<std::size_t>(1, count / kPerThread), 8});
  if (threads == 1) {
    for (std::size_t i = 0; i < count; ++i) work(i);
    return;
  }
  std::vector<std::thread> pool;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  for (std::size_t t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      try {
        for (std::size_t i = t; i < count; i += threads) work(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    });
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

// The tests of a deck without some readings of `deck`, made in the adjustment of that deck
// linearised at the solution with all readings (SnoopRounds::Updated). The legs whose readings
// changed are compared row by row with the adjustment's: rows that went (the differences of the
// removed reading, or every difference of its leg when the leg's first reading and so its time
// origin went) and rows that came (the merged differences) form U and S, the weights with a
// minus sign for the rows that went.
class RemovalUpdate {
 public:
  RemovalUpdate(const Deck& deck, const AdjustmentResult& base, const ReadingCofactors& cofactors,
                const VarianceModel& model)
      : deck_(deck), base_(base), cofactors_(cofactors), model_(model) {
    rows_.reserve(base.observations.size());
    for (const Observation& o : base.observations) rows_.push_back(linearise(o, base.values));
    // The gradient A'PV at the solution: zero to within CONVERGE, kept so that the prediction
    // of an unchanged model is the solution itself.
    gradient_ = Eigen::VectorXd::Zero(base.unknown_count());
    for (std::size_t i = 0; i < rows_.size(); ++i)
      add_row(gradient_, rows_[i], base.weights[i] * base.residuals[i].residual);
  }

  struct Prediction {
    ReadingTests tests;  ///< of the readings only (no difference tests)
    Eigen::VectorXd values;
    double vtpv = 0.0;
    int degrees_of_freedom = 0;
    /// The largest difference between a residual at the predicted solution and its linear
    /// prediction, in standard errors: how far the linearisation is from holding.
    double nonlinearity = 0.0;
  };

  // Nothing when the removal changes the unknowns or leaves the update singular: the caller
  // adjusts instead.
  [[nodiscard]] std::optional<Prediction> operator()(const Deck& without,
                                                     const BMethodLevels& levels) const {
    const UnknownIndex index(without.network.stations.size(), without.allocation);
    if (!same_unknowns(index, base_.unknowns)) return std::nullopt;
    const std::vector<Observation> obs = observations(without, index);
    std::vector<double> weights;
    {
      const std::vector<double> factors = model_.grouping != VarianceGrouping::Off
                                              ? model_.factors_for(without, obs)
                                              : std::vector<double>{};
      weights.reserve(obs.size());
      for (std::size_t i = 0; i < obs.size(); ++i)
        weights.push_back(weight(obs[i], without.options.variance) /
                          (factors.empty() ? 1.0 : factors[i]));
    }
    const std::vector<std::size_t> base_of = match_rows(without, obs, weights);
    // U S U': the rows that went and the rows that came, at the old solution.
    std::vector<LinearisedRow> changed;
    std::vector<double> s;
    std::vector<double> v0;
    std::vector<bool> kept(base_.observations.size(), false);
    for (std::size_t j = 0; j < obs.size(); ++j)
      if (base_of[j] != kNone) kept[base_of[j]] = true;
    for (std::size_t i = 0; i < kept.size(); ++i)
      if (!kept[i]) {
        changed.push_back(rows_[i]);
        s.push_back(-base_.weights[i]);
        v0.push_back(base_.residuals[i].residual);
      }
    std::vector<LinearisedRow> came_rows(obs.size());
    for (std::size_t j = 0; j < obs.size(); ++j)
      if (base_of[j] == kNone) {
        came_rows[j] = linearise(obs[j], base_.values);
        changed.push_back(came_rows[j]);
        s.push_back(weights[j]);
        v0.push_back(came_rows[j].value - obs[j].observed);
      }
    const auto r = static_cast<Eigen::Index>(changed.size());
    // A removal that changes many rows (the first reading of a run, with T0=RUN, moves
    // the time origin of all its legs) makes the update large and dense: adjusting is then
    // cheaper.
    if (r > kMostChangedRows) return std::nullopt;
    Eigen::VectorXd gradient = gradient_;
    for (Eigen::Index c = 0; c < r; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      add_row(gradient, changed[cu], s[cu] * v0[cu]);
    }
    // The model changed from the base by U S U' (all changed rows); from the previous call's by
    // the rows changed now that were not then, and with the opposite sign those changed then
    // that are not now (a merged difference whose next reading went too). Only that step is a
    // new low-rank update of Q; the earlier ones are kept (increments_).
    std::map<ChangeKey, Change> now;
    for (Eigen::Index c = 0; c < r; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      Change& change = now[{key_of(changed[cu]), s[cu]}];
      change.row = changed[cu];
      ++change.count;
    }
    std::vector<LinearisedRow> step;
    std::vector<double> step_s;
    const auto add_step = [&](const std::map<ChangeKey, Change>& from,
                              const std::map<ChangeKey, Change>& less, double sign) {
      for (const auto& [key, change] : from) {
        const auto other = less.find(key);
        const int left = change.count - (other == less.end() ? 0 : other->second.count);
        for (int i = 0; i < left; ++i) {
          step.push_back(change.row);
          step_s.push_back(sign * key.second);
        }
      }
    };
    add_step(now, applied_, 1.0);
    add_step(applied_, now, -1.0);
    if (!step.empty()) {
      std::optional<Increment> increment = increment_for(step, step_s);
      if (!increment) return std::nullopt;
      increments_.push_back(std::move(*increment));
    }
    applied_ = std::move(now);
    // delta = -Q' g', with Q' = Q - (the sum of the increments' zt' wt) and Q g' = Q g + the sum of
    // s_c v0_c Q a_c over the changed rows, whose Q a the steps solved for: no solve here.
    if (!q_gradient_) q_gradient_ = cofactors_.solve(gradient_);
    Eigen::VectorXd qg = *q_gradient_;
    for (Eigen::Index c = 0; c < r; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      qg += (s[cu] * v0[cu]) * solved_.at(key_of(changed[cu]));
    }
    for (const Increment& inc : increments_)
      qg.noalias() -= inc.zt.transpose() * (inc.wt * gradient);
    const Eigen::VectorXd delta = -qg;
    Prediction out;
    out.values = base_.values + delta;
    std::vector<double> v(obs.size());
    for (std::size_t j = 0; j < obs.size(); ++j) {
      const bool kept_row = base_of[j] != kNone;
      const LinearisedRow& row = kept_row ? rows_[base_of[j]] : came_rows[j];
      double value = kept_row ? base_.residuals[base_of[j]].residual : row.value - obs[j].observed;
      for (int a = 0; a < row.size; ++a) value += row.partials[a] * delta[row.unknowns[a]];
      v[j] = value;
      out.nonlinearity = std::max(out.nonlinearity,
                                  std::abs(evaluate(obs[j], out.values) - obs[j].observed - value) *
                                      std::sqrt(weights[j] / without.options.variance));
      out.vtpv += weights[j] * value * value;
    }
    out.degrees_of_freedom = static_cast<int>(obs.size()) - base_.unknown_count();
    const double variance = without.options.variance;
    const int df = out.degrees_of_freedom;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.tests.levels = levels;
    out.tests.tau_critical = df >= 2 ? tau_critical(levels.alpha0, df) : nan;
    out.tests.f_critical = df > levels.q ? f_critical(levels.alpha_q, levels.q, df) : nan;
    const TestedAdjustment tested{variance, out.vtpv, df, false};
    // Each reading's Local: kept from round to round when its rows are all the base's, made
    // afresh (with columns of Q solved for, into members) when not, so one thread at a time.
    const std::vector<ReadingLayout> layouts = reading_layout(without.network, obs);
    std::vector<CachedLocal*> cached_local(layouts.size(), nullptr);
    std::vector<std::optional<Local>> fresh(layouts.size());
    std::vector<std::size_t> base_rows;
    for (std::size_t i = 0; i < layouts.size(); ++i) {
      const std::vector<std::size_t>& rows = layouts[i].rows.observations;
      base_rows.clear();
      for (std::size_t j : rows) base_rows.push_back(base_of[j]);
      cached_local[i] = cached(base_rows);
      if (!cached_local[i])
        fresh[i] = local_of(
            rows,
            [&](std::size_t j) -> const LinearisedRow& {
              return base_of[j] != kNone ? rows_[base_of[j]] : came_rows[j];
            },
            [&](std::size_t j) { return weights[j]; });
    }
    // The tests themselves touch only their own reading's Local: the processor's threads share
    // them (the same results in any order).
    out.tests.readings.resize(layouts.size());
    const auto test_one = [&](std::size_t i) {
      const std::vector<std::size_t>& rows = layouts[i].rows.observations;
      const auto nr = static_cast<Eigen::Index>(rows.size());
      ReadingEvidence evidence;
      evidence.weights.resize(nr);
      evidence.misclosures.resize(nr);
      for (Eigen::Index t = 0; t < nr; ++t) {
        const std::size_t j = rows[static_cast<std::size_t>(t)];
        evidence.weights[t] = weights[j];
        evidence.misclosures[t] = -v[j];
      }
      // Q_vv' = Q_vv + (A Q U) K^-1 (A Q U)', one increment at a time: a kept reading keeps its
      // Q_vv' from round to round and takes only the new increments.
      if (CachedLocal* local = cached_local[i]) {
        for (; local->applied < increments_.size(); ++local->applied)
          local->current += correction(local->local, increments_[local->applied]);
        evidence.residual_cofactors = local->current;
      } else {
        evidence.residual_cofactors = fresh[i]->residual_cofactors;
        for (const Increment& inc : increments_)
          evidence.residual_cofactors += correction(*fresh[i], inc);
      }
      out.tests.readings[i] = test_reading(without, layouts[i], obs, evidence, tested, levels);
    };
    for_each_reading(layouts.size(), test_one);
    return out;
  }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  static constexpr Eigen::Index kMostChangedRows = 300;

  // A reading's rows restricted to their unknowns, and the cofactors of its residuals in the
  // adjustment (P^-1 - A Q A').
  struct Local : LocalRows {
    Eigen::MatrixXd residual_cofactors;
  };

  // Q_ij, from the factor's selected inverse where the pair is on its pattern, else from a
  // column solve (a merged difference couples stations two readings apart).
  double q_at(int a, int b) const {
    if (const std::optional<double> q = cofactors_.entry(a, b)) return *q;
    auto it = columns_.find(b);
    if (it == columns_.end()) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(base_.unknown_count());
      e[b] = 1.0;
      it = columns_.emplace(b, cofactors_.solve(e)).first;
    }
    return it->second[a];
  }

  template <typename RowOf, typename WeightOf>
  Local local_of(const std::vector<std::size_t>& rows, RowOf&& row_of, WeightOf&& weight_of) const {
    std::vector<LinearisedRow> linear;
    Eigen::VectorXd p(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t t = 0; t < rows.size(); ++t) {
      linear.push_back(row_of(rows[t]));
      p[static_cast<Eigen::Index>(t)] = weight_of(rows[t]);
    }
    Local local{local_rows(linear), {}};
    local.residual_cofactors =
        residual_cofactors(local, p, [this](int i, int j) { return q_at(i, j); });
    return local;
  }

  // Z' = (Q U)': the rows sqrt|s_c| (Q a_c)' for the changed rows a_c, each Q a solved for once
  // over the rounds (kept by the row's unknowns and partials) and the new ones in one batch.
  Eigen::MatrixXd solved_rows(const std::vector<LinearisedRow>& rows,
                              const std::vector<double>& scale) const {
    const auto n = static_cast<Eigen::Index>(base_.unknown_count());
    std::vector<RowKey> keys;
    std::vector<std::size_t> fresh;
    for (std::size_t c = 0; c < rows.size(); ++c) {
      keys.push_back(key_of(rows[c]));
      if (!solved_.count(keys.back()) &&
          std::find_if(fresh.begin(), fresh.end(),
                       [&](std::size_t f) { return keys[f] == keys.back(); }) == fresh.end())
        fresh.push_back(c);
    }
    if (!fresh.empty()) {
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(fresh.size()));
      for (std::size_t f = 0; f < fresh.size(); ++f) {
        const LinearisedRow& row = rows[fresh[f]];
        for (int e = 0; e < row.size; ++e)
          a(row.unknowns[e], static_cast<Eigen::Index>(f)) += row.partials[e];
      }
      const Eigen::MatrixXd qa = cofactors_.solve_columns(a);
      for (std::size_t f = 0; f < fresh.size(); ++f)
        solved_.emplace(keys[fresh[f]], qa.col(static_cast<Eigen::Index>(f)));
    }
    Eigen::MatrixXd zt(static_cast<Eigen::Index>(rows.size()), n);
    for (std::size_t c = 0; c < rows.size(); ++c)
      zt.row(static_cast<Eigen::Index>(c)) = scale[c] * solved_.at(keys[c]).transpose();
    return zt;
  }

  using RowKey = std::vector<std::pair<int, double>>;
  static RowKey key_of(const LinearisedRow& row) {
    RowKey key;
    for (int e = 0; e < row.size; ++e) key.emplace_back(row.unknowns[e], row.partials[e]);
    return key;
  }

  static void add_row(Eigen::VectorXd& gradient, const LinearisedRow& row, double factor) {
    for (int a = 0; a < row.size; ++a) gradient[row.unknowns[a]] += row.partials[a] * factor;
  }

  // A reading whose rows are all the adjustment's: its Local, made once, and its Q_vv' with the
  // first `applied` increments.
  struct CachedLocal {
    std::vector<std::size_t> rows;
    Local local;
    Eigen::MatrixXd current;
    std::size_t applied = 0;
  };

  // The CachedLocal of the reading whose rows are `rows` (indices into the adjustment's), made
  // at its first call; nullptr when a row is new.
  CachedLocal* cached(const std::vector<std::size_t>& rows) const {
    if (rows.empty() || std::find(rows.begin(), rows.end(), kNone) != rows.end()) return nullptr;
    const auto key = std::make_pair(rows.front(), rows.size());
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      CachedLocal entry;
      entry.rows = rows;
      entry.local = local_of(
          rows, [&](std::size_t i) -> const LinearisedRow& { return rows_[i]; },
          [&](std::size_t i) { return base_.weights[i]; });
      entry.current = entry.local.residual_cofactors;
      it = cache_.emplace(key, std::move(entry)).first;
    }
    return it->second.rows == rows ? &it->second : nullptr;
  }

  // One step of the update: the changed rows a_c with their signed weights s_c, applied to the
  // model of the previous step (Q_{k-1}). Each row carries sqrt|s| and S^-1 becomes the signs,
  // so that K = S^-1 + U'Q_{k-1}U is well scaled (the weights of latitude rows in radians and
  // elevation rows in metres differ by 10^14) and its condition number means something. Then
  // Q_k = Q_{k-1} - zt' wt with zt = (Q_{k-1} U)' and wt = K^-1 zt (Sherman-Morrison-Woodbury).
  struct Increment {
    Eigen::MatrixXd zt;
    Eigen::MatrixXd wt;
  };

  // Nothing when K is singular (the step leaves the adjustment undetermined).
  std::optional<Increment> increment_for(const std::vector<LinearisedRow>& rows,
                                         const std::vector<double>& s) const {
    const auto m = static_cast<Eigen::Index>(rows.size());
    std::vector<double> scale(rows.size());
    for (std::size_t c = 0; c < rows.size(); ++c) scale[c] = std::sqrt(std::abs(s[c]));
    // U'x for the columns x of a matrix held as its transpose `xt` (rows x n): U's columns are as
    // sparse as their rows (at most nine entries).
    const auto u_times = [&](const Eigen::MatrixXd& xt) {
      Eigen::MatrixXd out = Eigen::MatrixXd::Zero(xt.rows(), m);
      for (Eigen::Index c = 0; c < m; ++c) {
        const LinearisedRow& row = rows[static_cast<std::size_t>(c)];
        for (int e = 0; e < row.size; ++e)
          out.col(c) +=
              (row.partials[e] * scale[static_cast<std::size_t>(c)]) * xt.col(row.unknowns[e]);
      }
      return out;
    };
    // Q_{k-1} a = Q a - sum_j zt_j' (wt_j a), with Q a of each row solved once over the rounds.
    Increment inc;
    inc.zt = solved_rows(rows, scale);
    for (const Increment& earlier : increments_)
      inc.zt.noalias() -= u_times(earlier.wt).transpose() * earlier.zt;
    Eigen::MatrixXd k = u_times(inc.zt);
    k = 0.5 * (k + k.transpose()).eval();
    for (Eigen::Index c = 0; c < m; ++c) k(c, c) += s[static_cast<std::size_t>(c)] > 0 ? 1.0 : -1.0;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(k);
    if (!(lu.rcond() > 1e-12)) return std::nullopt;
    inc.wt = lu.inverse() * inc.zt;
    return inc;
  }

  // What the increment adds to the Q_vv of a reading: D (zt_l' wt_l) D' over its own unknowns l,
  // local^2 times the increment's rows instead of n.
  static Eigen::MatrixXd correction(const Local& local, const Increment& inc) {
    const auto m = inc.zt.rows();
    const auto nl = static_cast<Eigen::Index>(local.unknowns.size());
    Eigen::MatrixXd zl(m, nl), wl(m, nl);
    for (Eigen::Index a = 0; a < nl; ++a) {
      zl.col(a) = inc.zt.col(local.unknowns[static_cast<std::size_t>(a)]);
      wl.col(a) = inc.wt.col(local.unknowns[static_cast<std::size_t>(a)]);
    }
    const Eigen::MatrixXd yz = local.design * zl.transpose();
    const Eigen::MatrixXd yw = local.design * wl.transpose();
    const Eigen::MatrixXd c = yz * yw.transpose();
    return 0.5 * (c + c.transpose());
  }

  // For each observation of `without`, the same row of the adjustment's, or kNone.
  std::vector<std::size_t> match_rows(const Deck& without, const std::vector<Observation>& obs,
                                      const std::vector<double>& weights) const {
    const std::vector<Observation>& old = base_.observations;
    std::vector<std::size_t> out(obs.size(), kNone);
    // The adjustment's rows of each leg, by what identifies a difference within it.
    using Key = std::tuple<double, double, int>;
    std::vector<std::map<Key, std::size_t>> by_leg(deck_.network.legs.size());
    std::vector<std::size_t> others;
    for (std::size_t i = 0; i < old.size(); ++i) {
      if (old[i].kind == ObservationKind::InertialDifference)
        by_leg[old[i].leg].emplace(
            Key{old[i].t_from, old[i].t_to, static_cast<int>(old[i].component)}, i);
      else
        others.push_back(i);
    }
    std::size_t other = 0;
    for (std::size_t j = 0; j < obs.size(); ++j) {
      const Observation& o = obs[j];
      std::size_t i = kNone;
      if (o.kind == ObservationKind::InertialDifference) {
        if (o.leg >= by_leg.size() || without.network.legs.size() != deck_.network.legs.size())
          continue;
        const auto& leg = by_leg[o.leg];
        const auto it = leg.find(Key{o.t_from, o.t_to, static_cast<int>(o.component)});
        if (it != leg.end()) i = it->second;
      } else if (other < others.size()) {
        i = others[other++];
      }
      if (i != kNone && same_row(old[i], base_.weights[i], o, weights[j])) out[j] = i;
    }
    return out;
  }

  const Deck& deck_;
  const AdjustmentResult& base_;
  const ReadingCofactors& cofactors_;
  const VarianceModel& model_;
  std::vector<LinearisedRow> rows_;
  Eigen::VectorXd gradient_;
  mutable std::optional<Eigen::VectorXd> q_gradient_;         // Q gradient_, at the first round
  mutable std::unordered_map<int, Eigen::VectorXd> columns_;  // Q e_j, by j
  mutable std::map<RowKey, Eigen::VectorXd> solved_;          // Q a, by the row a
  // The changed rows of the last call against the base, by row and signed weight, and the steps
  // of the update that took the base's Q to that call's.
  struct Change {
    LinearisedRow row;
    int count = 0;
  };
  using ChangeKey = std::pair<RowKey, double>;
  mutable std::map<ChangeKey, Change> applied_;
  mutable std::vector<Increment> increments_;
  struct PairHash {
    std::size_t operator()(const std::pair<std::size_t, std::size_t>& k) const {
      return std::hash<std::size_t>()(k.first * 8 + k.second);
    }
  };
  mutable std::unordered_map<std::pair<std::size_t, std::size_t>, CachedLocal, PairHash> cache_;
};

}  // namespace

Suspect suspect_from(const ReadingTest& worst, ReadingRef ref, int round,
                     const BMethodLevels& levels, double variance, int tested) {
  Suspect s;
  s.ref = ref;
  s.line = worst.line;
  s.sequence = worst.sequence;
  s.ssn = worst.ssn;
  s.leg_number = worst.leg_number;
  s.round = round;
  s.statistic = worst.statistic;
  s.critical = levels.critical_q;
  s.f_statistic = worst.f_statistic;
  s.blunder = worst.blunder;
  s.p_value = chi_square_p_value(levels.q, worst.statistic);
  s.p_value_family = family_level(s.p_value, tested);
  const Eigen::Matrix3d covariance = variance * worst.information.inverse();
  s.blunder_sd = covariance.diagonal().cwiseSqrt();
  return s;
}

int suspect_limit(const Options& options, int tested) {
  if (options.max_suspects > 0) return options.max_suspects;
  return std::max(kSnoopRounds, tested / 20);
}

SnoopingResult snoop(const Deck& deck, const AdjustmentResult& result, const VarianceModel& model,
                     SnoopRounds rounds, const ProgressSink& progress) {
  SnoopingResult out;
  out.all_readings = summary_of(result);
  report_phase(progress, "reading tests: the cofactors of every reading's blunder test");
  auto cofactors = std::make_unique<ReadingCofactors>(result);
  // The level follows from the readings the first round finds testable and stays for all
  // rounds: a family-wise level for the list the rounds make, not for each round's list.
  LevelledReadingTests first = test_readings_at_deck_level(deck, result, *cofactors);
  out.tests = std::move(first.tests);
  out.level = first.level;
  const int tested = out.tests.testable_count();
  const BMethodLevels levels = out.level.in_force;
  const int limit = suspect_limit(deck.options, tested);
  out.suspect_limit = limit;
  const double variance = deck.options.variance;
  report_phase(progress, "reliability: the minimal detectable blunders of " +
                             std::to_string(tested) + " readings");
  out.external = external_reliability(deck, result, *cofactors, out.tests, deck.options.external);
  if (deck.options.snoop == SnoopMode::Off) return out;
  // original[l][k]: index in the given deck's leg l of reading k of the current deck's leg l.
  std::vector<std::vector<std::size_t>> original(deck.network.legs.size());
  for (std::size_t l = 0; l < original.size(); ++l) {
    original[l].resize(deck.network.legs[l].readings.size());
    for (std::size_t k = 0; k < original[l].size(); ++k) original[l][k] = k;
  }
  // The last adjustment made (the base of the updates), its deck, and the deck without the
  // suspects found since, whose tests are `tests` (predicted from the base when `predicted`).
  const AdjustmentResult* base = &result;
  std::optional<AdjustmentResult> adjusted;
  Deck base_deck = deck;
  Deck current_deck = deck;
  std::optional<RemovalUpdate> update;
  if (rounds == SnoopRounds::Updated) update.emplace(deck, result, *cofactors, model);
  std::optional<RemovalUpdate::Prediction> predicted;
  ReadingTests later;
  const ReadingTests* tests = &out.tests;
  bool tests_current = true;  // `tests` are of current_deck, whose readings `original` maps
  int df = result.degrees_of_freedom;
  // Adjusts the current deck from the base solution and makes it the base; false (with
  // out.stopped said) when it is undetermined.
  const auto adjust_current = [&](int cause_line, bool covariances) {
    // The update and its cofactors (a factor and its selected inverse) are made again from the
    // new base, if at all: freed first, they do not add to the peak memory of the adjustment.
    AdjustmentOptions options = round_options(*base);
    options.covariances = covariances;
    report_phase(progress, "data snooping: the adjustment without the " +
                               std::to_string(out.suspects.size()) + " suspect readings");
    update.reset();
    cofactors.reset();
    try {
      adjusted = adjust_with(current_deck, model, options);
    } catch (const AdjustmentError& e) {
      out.stopped = "removing the reading on line " + std::to_string(cause_line) +
                    " leaves the adjustment undetermined: " + e.what();
      return false;
    }
    ++out.adjustments;
    base = &*adjusted;
    base_deck = current_deck;
    df = base->degrees_of_freedom;
    return true;
  };
  // Tests the base's readings, from its own cofactors.
  const auto retest = [&] {
    update.reset();
    cofactors = std::make_unique<ReadingCofactors>(*base);
    if (rounds == SnoopRounds::Updated) update.emplace(base_deck, *base, *cofactors, model);
    later = test_readings(base_deck, *base, *cofactors, levels);
    tests = &later;
    tests_current = true;
    predicted.reset();
  };
  for (int round = 1;;) {
    if (round <= limit)
      report_phase(progress, "data snooping round " + std::to_string(round) + " (at most " +
                                 std::to_string(limit) + ")");
    const ReadingTest* worst = round <= limit ? most_significant(*tests) : nullptr;
    if (!worst) {
      if (predicted) {
        // The predicted rounds end with the adjustment of the cleaned deck. A solution farther
        // than CONVERGE from the predicted one means the linearisation did not hold: the rounds
        // go on from the new solution, with tests of its own.
        // Its summary is all the listing prints of it: no covariances, unless the rounds go on.
        if (!adjust_current(out.suspects.back().line, false)) break;
        if (largest_shift(deck, *base, predicted->values, base->values) > deck.options.converge) {
          if (!adjust_current(out.suspects.back().line, true)) break;
          retest();
          if (round <= limit) continue;
        }
      }
      if (round > limit && most_significant(*tests))
        out.stopped =
            "the snooping stopped after " + std::to_string(limit) + " suspects (SNOOPMAX=)";
      break;
    }
    if (df <= 3) {
      out.stopped = "no degrees of freedom would be left after removing the reading on line " +
                    std::to_string(worst->line);
      if (predicted) adjust_current(out.suspects.back().line, false);
      break;
    }
    const Suspect s =
        suspect_from(*worst, {worst->ref.leg, original[worst->ref.leg][worst->ref.reading]}, round,
                     levels, variance, tested);
    Deck next = without_reading(current_deck, worst->ref);
    auto& map = original[worst->ref.leg];
    map.erase(map.begin() + static_cast<std::ptrdiff_t>(worst->ref.reading));
    tests_current = false;  // until the deck without the suspect is tested
    out.suspects.push_back(s);
    ++round;
    std::optional<RemovalUpdate::Prediction> guess;
    if (update) guess = (*update)(next, levels);
    current_deck = std::move(next);
    // The update is the model linearised at the base solution; eq. 3.2 multiplies parameters
    // with coordinate differences. Its statistics differ from an adjustment's by a few parts
    // in 10^6: on data/arizona.dat by 1.5e-7 in its three rounds, by at most 7e-6 in the
    // fifty of ALPHA0=0.05. A removal with more nonlinearity (Prediction::nonlinearity) than
    // kUpdateNonlinearity (a blunder that moves the solution by decimetres) is adjusted
    // instead: the update's figures would drift further.
    if (guess && guess->nonlinearity > kUpdateNonlinearity) guess.reset();
    if (guess) {
      predicted = std::move(guess);
      tests_current = true;
      tests = &predicted->tests;
      df = predicted->degrees_of_freedom;
    } else {
      if (!adjust_current(s.line, true)) break;
      retest();
    }
  }
  // Flagged: above the B-method's per-reading value in the last round's tests, not suspect.
  // (Not when the snooping stopped on a removal that left the adjustment undetermined: the last
  // tests are then of the deck before that removal, and `original` no longer maps them.)
  if (tests_current && out.level.per_reading.critical_q < levels.critical_q) {
    for (const ReadingTest& t : tests->readings)
      if (t.testable && !t.rejected && t.statistic > out.level.per_reading.critical_q)
        out.flagged.push_back(suspect_from(t, {t.ref.leg, original[t.ref.leg][t.ref.reading]}, 0,
                                           levels, variance, tested));
    std::sort(out.flagged.begin(), out.flagged.end(), [](const Suspect& a, const Suspect& b) {
      return a.statistic != b.statistic ? a.statistic > b.statistic : a.line < b.line;
    });
  }
  if (adjusted && deck.options.snoop == SnoopMode::Remove) {
    // SNOOP=REMOVE prints the cleaned adjustment in full (sections 3 to 16): it is made again
    // from the deck's preliminary values with the deck's own ordering, as the listing of that
    // deck alone would show it.
    adjusted = adjust_with(base_deck, model);
  }
  if (adjusted) {
    out.cleaned_summary = summary_of(*adjusted);
    out.cleaned_deck = std::move(base_deck);
    out.cleaned = std::move(adjusted);
  }
  return out;
}

}  // namespace inertc

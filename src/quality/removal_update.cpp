#include "inertc/quality/removal_update.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "inertc/solve/threads.hpp"

namespace inertc {

namespace {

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

// Calls work(i) for i in [0, count) by parallel_for, on up to `threads_asked` threads (0:
// available_threads()) when there are enough readings to be worth them (a snooping round of a
// 70 x 70 grid tests 19,600).
void for_each_reading(std::size_t count, unsigned threads_asked,
                      const std::function<void(std::size_t)>& work) {
  constexpr std::size_t kPerThread = 1000;
  const auto threads = static_cast<unsigned>(std::min<std::size_t>(
      {pool_size(threads_asked, count), std::max<std::size_t>(1, count / kPerThread), 8}));
  parallel_for(count, threads, work);
}

}  // namespace

// The legs whose readings changed are compared row by row with the adjustment's: rows that went
// (the differences of the removed reading, or every difference of its leg when the leg's first
// reading and so its time origin went) and rows that came (the merged differences) form U and
// S, the weights with a minus sign for the rows that went.
class RemovalUpdate::Impl {
 public:
  Impl(const Deck& deck, const AdjustmentResult& base, const Cofactors& cofactors,
       const VarianceModel& model, unsigned threads)
      : deck_(deck), base_(base), cofactors_(cofactors), model_(model), threads_(threads) {
    rows_ = system_at_solution(base).rows;
    // The gradient A'PV at the solution: zero to within CONVERGE, kept so that the prediction
    // of an unchanged model is the solution itself.
    gradient_ = Eigen::VectorXd::Zero(base.unknown_count());
    for (std::size_t i = 0; i < rows_.size(); ++i)
      add_row(gradient_, rows_[i], base.weights[i] * base.residuals[i].residual);
  }

  using Prediction = RemovalUpdate::Prediction;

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
    std::vector<double> row_nonlinearity(obs.size());
    for (std::size_t j = 0; j < obs.size(); ++j) {
      const bool kept_row = base_of[j] != kNone;
      const LinearisedRow& row = kept_row ? rows_[base_of[j]] : came_rows[j];
      double value = kept_row ? base_.residuals[base_of[j]].residual : row.value - obs[j].observed;
      for (int a = 0; a < row.size; ++a) value += row.partials[a] * delta[row.unknowns[a]];
      v[j] = value;
      row_nonlinearity[j] = std::abs(evaluate(obs[j], out.values) - obs[j].observed - value) *
                            std::sqrt(weights[j] / without.options.variance);
      out.nonlinearity = std::max(out.nonlinearity, row_nonlinearity[j]);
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
    out.reading_nonlinearity.assign(layouts.size(), 0.0);
    for (std::size_t i = 0; i < layouts.size(); ++i)
      for (std::size_t j : layouts[i].rows.observations)
        out.reading_nonlinearity[i] = std::max(out.reading_nonlinearity[i], row_nonlinearity[j]);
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
      ReadingEvidence evidence = reading_evidence(
          layouts[i].rows.observations, [&](std::size_t j) { return weights[j]; },
          [&](std::size_t j) { return -v[j]; });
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
    for_each_reading(layouts.size(), threads_, test_one);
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
  const Cofactors& cofactors_;
  const VarianceModel& model_;
  unsigned threads_ = 0;  // of the predicted tests (0: available_threads())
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

RemovalUpdate::RemovalUpdate(const Deck& deck, const AdjustmentResult& base,
                             const Cofactors& cofactors, const VarianceModel& model,
                             unsigned threads)
    : impl_(std::make_unique<Impl>(deck, base, cofactors, model, threads)) {}
RemovalUpdate::RemovalUpdate(RemovalUpdate&&) noexcept = default;
RemovalUpdate& RemovalUpdate::operator=(RemovalUpdate&&) noexcept = default;
RemovalUpdate::~RemovalUpdate() = default;

std::optional<RemovalUpdate::Prediction> RemovalUpdate::operator()(
    const Deck& without, const BMethodLevels& levels) const {
  return (*impl_)(without, levels);
}

}  // namespace inertc

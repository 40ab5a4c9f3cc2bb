#include "query/similarity_search.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <mutex>
#include <queue>

#include "query/best_matches.h"

namespace vp::server {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
// Bounds handed to the cores at once: enough to keep them busy, few enough that the threshold a
// bound may stop at (the `candidates`-th smallest so far) tightens as the search goes.
constexpr std::size_t kBoundBatch = 32;
// With step 3a, the candidates bounded (times those registered whole) before the best of them are
// estimated out of order to set a threshold for the rest.
constexpr std::size_t kWarmUp = 2;

// Adds the wall time from its making to its end to `to`.
class StepTimer {
 public:
  explicit StepTimer(double& to) : to_(to) {}
  ~StepTimer() { to_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
  StepTimer(const StepTimer&) = delete;
  StepTimer& operator=(const StepTimer&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  double& to_;
  Clock::time_point start_ = Clock::now();
};

struct ById {
  bool operator()(const Match& a, const Match& b) const { return a.id < b.id; }
};

Match match_of(const std::string& id, const std::string& name, const Dissimilarity& r) {
  return {id, name, r.d, r.d_vmi, r.d_saliency, r.rotation};
}

// A candidate's D, or an estimate of it, unless it is at least `worst` (nullopt).
using Score = std::function<std::optional<double>(std::size_t candidate, double worst)>;
// Candidates (indices into the ranked ones) in order of their scores, equal scores by model id.
using BestCandidates = BestMatches<std::size_t, std::function<bool(std::size_t, std::size_t)>>;

// Scores `order` (candidates by increasing low-band bound) from its start on every core, each
// worker taking the next candidate as soon as it is free (no batches waiting for their slowest),
// until `budget` are scored (`scored` counts them) or the best are proven (the worst kept at most
// the next bound and `rest`, what every model not bounded is at least; -infinity: `order` is not
// in bound order, and nothing is proven). Each score stops once it
// cannot enter the best as they stand when it starts; those that finish are offered. Returns how
// many of `order` were taken. Which candidates are scored does not depend on timing except that a
// proof may come a score or two later.
std::size_t score_in_order(const Score& score, const std::vector<double>& tight,
                           const std::vector<std::size_t>& order, double rest, std::size_t budget,
                           BestCandidates& best, std::size_t& scored, bool& proven) {
  std::mutex mutex;  // guards best, scored, proven and taken
  std::size_t taken = 0;
  auto worker = [&] {
    for (;;) {
      std::size_t candidate = 0;
      double worst = 0;
      {
        const std::lock_guard lock(mutex);
        if (taken == order.size() || scored >= budget || proven) return;
        if (best.proves_exact(std::min(rest, tight[order[taken]]))) {
          proven = true;
          return;
        }
        candidate = order[taken++];
        ++scored;
        worst = best.worst();
      }
      const std::optional<double> d = score(candidate, worst);
      if (!d) continue;
      const std::lock_guard lock(mutex);
      best.offer(candidate, *d);
    }
  };
  tbb::task_group workers;
  const int count = std::max(1, tbb::this_task_arena::max_concurrency());
  for (int i = 0; i < count; ++i) workers.run(worker);
  workers.wait();  // the calling thread works too; a worker's exception is rethrown here
  return taken;
}

}  // namespace

SimilaritySearch::SimilaritySearch(const Comparer& comparer, SearchBudget budget, ModelIndex& index)
    : comparer_(comparer),
      low_band_bound_(comparer),
      grid_screen_(comparer),
      budget_(budget),
      index_(index) {}

QueryDescriptor SimilaritySearch::from_signature(HarmonicSignature signature) const {
  QueryDescriptor query;
  query.signature = index_.as_held(std::move(signature));
  query.features = comparer_.features(query.signature);
  return query;
}

std::optional<QueryDescriptor> SimilaritySearch::stored(const std::string& id) const {
  auto model = index_.find(id);
  if (!model) return std::nullopt;
  return from_signature(std::move(model->signature));
}

std::vector<Match> SimilaritySearch::search(const QueryDescriptor& query, std::size_t k,
                                            bool exhaustive) const {
  return exhaustive ? register_all(query, k) : search(query, k, budget_);
}

std::vector<Match> SimilaritySearch::register_all(const QueryDescriptor& query,
                                                  std::size_t k) const {
  const std::vector<std::string> ids = index_.ids();
  std::vector<std::optional<Match>> scored(ids.size());
  tbb::parallel_for(std::size_t{0}, ids.size(), [&](std::size_t i) {
    const auto model = index_.find(ids[i]);  // deleted meanwhile: skipped
    if (!model) return;
    scored[i] =
        match_of(model->id, model->name, comparer_.compare(query.signature, model->signature));
  });
  BestMatches<Match, ById> best(k);
  for (auto& match : scored) {
    if (match) best.offer(*match, match->d);
  }
  return std::move(best).take();
}

// The models nearest by features (or the best screened of more of them, best first), and
// `beyond`: what the features say of every model not among the first `bounds` of them (the one
// after the last to be bounded, the least of those screened out; infinity when none is left).
std::pair<std::vector<Candidate>, double> SimilaritySearch::first_step(const QueryDescriptor& query,
                                                                       std::size_t bounds,
                                                                       std::size_t screened,
                                                                       SearchReport& done) const {
  if (bounds != std::numeric_limits<std::size_t>::max() && screened > bounds + 1 &&
      index_.size() > bounds + 1) {
    const GridScreen::Query screen_query = grid_screen_.prepare(query.signature, query.features);
    ScreenedCandidates found = index_.screened(query.features, screened, bounds,
                                               grid_screen_.candidate_screen(screen_query));
    done.screened = std::min(screened, index_.size());
    return {std::move(found.kept), found.rest};
  }
  const std::size_t fetch = bounds == std::numeric_limits<std::size_t>::max()
                                ? index_.size()
                                : std::min(index_.size(), bounds + 1);
  std::vector<Candidate> ranked = index_.nearest(query.features, fetch);
  const bool fetched_all = ranked.size() < fetch || fetch >= index_.size();
  double beyond = infinity;
  if (ranked.size() > bounds) {
    beyond = ranked[bounds].bound;
  } else if (!fetched_all && !ranked.empty()) {
    beyond = ranked.back().bound;
  }
  return {std::move(ranked), beyond};
}

std::vector<Match> SimilaritySearch::search(const QueryDescriptor& query, std::size_t k,
                                            SearchBudget budget, SearchReport* report) const {
  SearchReport done;
  const std::size_t candidates = std::max(budget.candidates, k);
  const std::size_t bounds = std::max(budget.bounds, candidates);
  // Step 3a when asked for: the candidates are first scored by an estimate of D (at most those
  // bounded).
  const bool refine = std::min(budget.refined, bounds) > candidates;
  const std::size_t scores = refine ? std::min(budget.refined, bounds) : candidates;
  // 1. The models to bound, and what the features say of every model not among them.
  // (Named, not a structured binding: the lambdas below capture them.)
  std::pair<std::vector<Candidate>, double> first = [&] {
    const StepTimer timer(done.seconds.screen);
    return first_step(query, bounds, budget.screened, done);
  }();
  const std::vector<Candidate>& ranked = first.first;
  const double beyond = first.second;
  const std::size_t bounded_limit = std::min(ranked.size(), bounds);
  // What the features say of the candidates from i on (screened ones are not in feature order).
  std::vector<double> unbounded(bounded_limit + 1, beyond);
  for (std::size_t i = bounded_limit; i-- > 0;) {
    unbounded[i] = std::min(unbounded[i + 1], ranked[i].bound);
  }
  std::vector<double> tight(ranked.size(), 0.0);
  std::vector<LowBandBound::Detail> detail(bounded_limit);  // each sphere's bound, for step 3
  const LowBandBound::Query bound_query = low_band_bound_.prepare(query.signature);

  // A candidate registered on the grid (step 3, or 3b), and estimated (step 3a).
  std::vector<std::optional<Dissimilarity>> registered(bounded_limit);
  const Score register_whole = [&](std::size_t c, double worst) -> std::optional<double> {
    registered[c] =
        comparer_.compare_unless(query.signature, ranked[c].signature, worst, detail[c].floors);
    return registered[c] ? std::optional(registered[c]->d) : std::nullopt;
  };
  std::vector<char> estimated(refine ? bounded_limit : 0, 0);
  const Score estimate = [&](std::size_t c, double worst) -> std::optional<double> {
    estimated[c] = 1;
    return comparer_.refine_unless(query.signature, ranked[c].signature, detail[c].starts, worst,
                                   detail[c].floors);
  };
  const Score& score = refine ? estimate : register_whole;  // step 3's score of a candidate
  const std::function<bool(std::size_t, std::size_t)> by_id = [&](std::size_t a, std::size_t b) {
    return ranked[a].id < ranked[b].id;
  };
  auto finish = [&](std::vector<std::size_t> chosen) {  // their matches, and the report
    std::vector<Match> out;
    for (const std::size_t c : chosen)
      out.push_back(match_of(ranked[c].id, ranked[c].name, *registered[c]));
    if (report) *report = done;
    return out;
  };
  // The k best D (or the `candidates` best estimates) so far.
  BestCandidates best(refine ? candidates : k, by_id);
  std::size_t& scored = refine ? done.refined : done.registered;
  bool proven = false;

  // Candidates bounded but not scored, smallest low-band bound first.
  auto later = [&](std::size_t a, std::size_t b) { return tight[a] > tight[b]; };
  std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(later)> waiting(later);
  // The `scores` smallest low-band bounds so far (a max-heap): a candidate bounded above the
  // largest of them can never be scored (those below come first and use up the budget), nor can
  // one above the worst kept enter the best, so its bound stops there (LowBandBound).
  std::priority_queue<double> smallest;
  std::size_t next = 0;  // the next ranked candidate to bound
  for (;;) {
    // What every model not yet bounded is at least by its features.
    const double rest = unbounded[next];
    const double lowest_waiting = waiting.empty() ? infinity : tight[waiting.top()];
    if (proven || best.proves_exact(std::min(rest, lowest_waiting))) {
      proven = true;
      break;
    }
    if (scored >= scores) break;
    // With step 3a, the best of the first candidates bounded are estimated at once, out of bound
    // order: it is the best estimates that are kept, so the answer does not change, but the
    // worst kept then stops the bounds of the others early.
    const bool in_order = lowest_waiting <= rest || next >= bounded_limit;
    const bool warm_up =
        refine && best.size() < candidates && next >= std::min(bounded_limit, kWarmUp * candidates);
    if (!waiting.empty() && (in_order || warm_up)) {
      // 3. Score, in bound order on every core, the waiting candidates no unbounded model can
      // undercut (all of them once every candidate is bounded), or those the warm-up takes.
      std::vector<std::size_t> order;
      const std::size_t most = in_order ? waiting.size() : candidates - best.size();
      while (!waiting.empty() && order.size() < most &&
             (next >= bounded_limit || !in_order || tight[waiting.top()] <= rest)) {
        order.push_back(waiting.top());
        waiting.pop();
      }
      const StepTimer timer(done.seconds.scores);
      const std::size_t taken =
          score_in_order(score, tight, order, rest, scores, best, scored, proven);
      for (std::size_t i = taken; i < order.size(); ++i) waiting.push(order[i]);
      continue;
    }
    if (next >= bounded_limit) {  // nothing left to bound or score
      proven = beyond == infinity;
      break;
    }
    // 2. Bound the next candidates by their low bands.
    const std::size_t end = std::min(bounded_limit, next + kBoundBatch);
    const double enough =
        std::min(best.worst(), smallest.size() == scores ? smallest.top() : infinity);
    {
      const StepTimer timer(done.seconds.bounds);
      tbb::parallel_for(next, end, [&](std::size_t i) {
        tight[i] = std::max(ranked[i].bound,
                            low_band_bound_(bound_query, ranked[i].signature, enough, &detail[i]));
      });
    }
    for (std::size_t i = next; i < end; ++i) done.bound_searches += detail[i].searches;
    for (std::size_t i = next; i < end; ++i) {
      waiting.push(i);
      if (scores >= bounded_limit) continue;  // the budget prunes nothing
      smallest.push(tight[i]);
      if (smallest.size() > scores) smallest.pop();
    }
    done.bounded += end - next;
    next = end;
  }
  std::vector<std::size_t> kept = std::move(best).take();
  if (!refine) {
    done.exact = proven;
    return finish(std::move(kept));
  }
  // 3b. The best estimated registered on the grid, best estimate first, on every core; not in
  // bound order, so no bound may end it early (`rest` -infinity).
  BestCandidates answer(k, by_id);
  bool unused = false;
  {
    const StepTimer timer(done.seconds.registration);
    score_in_order(register_whole, tight, kept, -infinity, kept.size(), answer, done.registered,
                   unused);
  }
  // Exact when no model left off the grid can undercut the k-th best D. The estimates are not
  // bounds: what is left off is at least its low-band bound (those estimated and not kept), or
  // what the models not estimated are at least (the next bound, the features of the rest).
  double left_off = std::min(unbounded[next], waiting.empty() ? infinity : tight[waiting.top()]);
  for (std::size_t c = 0; c < bounded_limit; ++c) {
    if (estimated[c] && std::find(kept.begin(), kept.end(), c) == kept.end()) {
      left_off = std::min(left_off, tight[c]);
    }
  }
  done.exact = answer.proves_exact(left_off);
  return finish(std::move(answer).take());
}

}  // namespace vp::server

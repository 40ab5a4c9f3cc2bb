#include "query/similarity_search.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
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

struct ById {
  bool operator()(const Match& a, const Match& b) const { return a.id < b.id; }
};

Match match_of(const Candidate& c, const Dissimilarity& r) {
  return {c.id, c.name, r.d, r.d_vmi, r.d_saliency, r.rotation};
}

// Registers `order` (candidates by increasing low-band bound) from its start on every core, each
// worker taking the next candidate as soon as it is free (no batches waiting for their slowest),
// until `budget` are registered or the k best are proven (the k-th best D at most the next bound
// and `rest`, what every model not bounded is at least). Each registration stops once it cannot
// enter the k best as they stand when it starts (its spheres not yet registered counted at their
// low-band bounds): the same k best, less work; those that finish are offered. Returns how many
// of `order` were taken. Which candidates are registered does not depend on timing except that a
// proof may come a registration or two later; the k best are the k best of those registered.
std::size_t register_in_order(const Comparer& comparer, const HarmonicSignature& query,
                              const std::vector<Candidate>& ranked,
                              const std::vector<double>& tight,
                              const std::vector<LowBandBound::Detail>& detail,
                              const std::vector<std::size_t>& order, double rest,
                              std::size_t budget, BestMatches<Match, ById>& best,
                              SearchReport& done) {
  std::mutex mutex;  // guards best, done and taken
  std::size_t taken = 0;
  auto worker = [&] {
    for (;;) {
      std::size_t candidate = 0;
      double worst = 0;
      {
        const std::lock_guard lock(mutex);
        if (taken == order.size() || done.registered >= budget || done.exact) return;
        if (best.proves_exact(std::min(rest, tight[order[taken]]))) {
          done.exact = true;
          return;
        }
        candidate = order[taken++];
        ++done.registered;
        worst = best.worst();
      }
      const std::optional<Dissimilarity> r = comparer.compare_unless(
          query, ranked[candidate].signature, worst, detail[candidate].floors);
      if (!r) continue;
      const std::lock_guard lock(mutex);
      best.offer(match_of(ranked[candidate], *r), r->d);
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
    const Dissimilarity r = comparer_.compare(query.signature, model->signature);
    scored[i] = Match{model->id, model->name, r.d, r.d_vmi, r.d_saliency, r.rotation};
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
    const CandidateScreen screen{
        grid_screen_.spheres(), grid_screen_.terms(), kGridBatch,
        [&](std::span<const float* const> rows, std::span<const float> low,
            std::span<double> values) { grid_screen_(screen_query, rows, low, values); }};
    ScreenedCandidates found = index_.screened(query.features, screened, bounds, screen);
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
  // 1. The models to bound, and what the features say of every model not among them.
  // (Named, not a structured binding: the lambdas below capture them.)
  std::pair<std::vector<Candidate>, double> first =
      first_step(query, bounds, budget.screened, done);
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

  // Candidates bounded but not registered, smallest low-band bound first.
  auto later = [&](std::size_t a, std::size_t b) { return tight[a] > tight[b]; };
  std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(later)> waiting(later);
  BestMatches<Match, ById> best(k);
  // The `candidates` smallest low-band bounds so far (a max-heap): a candidate bounded above the
  // largest of them can never be registered (those below come first and use up the budget), nor
  // can one above the k-th best D enter the k best, so its bound stops there (LowBandBound).
  std::priority_queue<double> smallest;
  std::size_t next = 0;  // the next ranked candidate to bound
  for (;;) {
    // What every model not yet bounded is at least by its features.
    const double rest = unbounded[next];
    const double lowest_waiting = waiting.empty() ? infinity : tight[waiting.top()];
    if (best.proves_exact(std::min(rest, lowest_waiting))) {
      done.exact = true;
      break;
    }
    if (done.registered >= candidates) break;
    if (!waiting.empty() && (lowest_waiting <= rest || next >= bounded_limit)) {
      // 3. Register, in bound order on every core, the waiting candidates no unbounded model can
      // undercut (all of them once every candidate is bounded).
      std::vector<std::size_t> order;
      while (!waiting.empty() && (next >= bounded_limit || tight[waiting.top()] <= rest)) {
        order.push_back(waiting.top());
        waiting.pop();
      }
      const std::size_t taken = register_in_order(comparer_, query.signature, ranked, tight, detail,
                                                  order, rest, candidates, best, done);
      for (std::size_t i = taken; i < order.size(); ++i) waiting.push(order[i]);
      continue;
    }
    if (next >= bounded_limit) {  // nothing left to bound or register
      done.exact = beyond == infinity;
      break;
    }
    // 2. Bound the next candidates by their low bands.
    const std::size_t end = std::min(bounded_limit, next + kBoundBatch);
    const double enough =
        std::min(best.worst(), smallest.size() == candidates ? smallest.top() : infinity);
    tbb::parallel_for(next, end, [&](std::size_t i) {
      tight[i] = std::max(ranked[i].bound,
                          low_band_bound_(bound_query, ranked[i].signature, enough, &detail[i]));
    });
    for (std::size_t i = next; i < end; ++i) done.bound_searches += detail[i].searches;
    for (std::size_t i = next; i < end; ++i) {
      waiting.push(i);
      if (candidates >= bounded_limit) continue;  // the budget prunes nothing
      smallest.push(tight[i]);
      if (smallest.size() > candidates) smallest.pop();
    }
    done.bounded += end - next;
    next = end;
  }
  if (report) *report = done;
  return std::move(best).take();
}

}  // namespace vp::server

#include "viewpoint_selection/sensing.h"

namespace viewpoint_selection {

using retrieval_core::CellState;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;

const char* stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::kTargetDetected: return "target_detected";
    case StopReason::kCoverageReached: return "coverage_reached";
    case StopReason::kGainBelowMinimum: return "gain_below_minimum";
    case StopReason::kNoUsefulView: return "no_useful_view";
    case StopReason::kViewCap: return "view_cap";
    case StopReason::kBackendFailure: return "backend_failure";
  }
  return "unknown";
}

namespace {

enum class Taken { kYes, kChooseAgain, kFailed };

// Moves to v and captures. A view the backend cannot reach is refused to the selector (it and its
// neighbours are not offered again) and, when `may_retry`, to be chosen again; any other failure ends
// the loop.
Taken take(ViewpointSource& selector, SensingBackend& backend, const Viewpoint& v, bool may_retry, SensingResult* result) {
  std::string error;
  if (backend.moveAndCapture(v, &error)) {
    result->views.push_back(v);
    return Taken::kYes;
  }
  if (backend.lastViewUnreachable()) selector.refuse(v);
  if (backend.lastViewUnreachable() && may_retry) {
    ++result->unreachable;
    return Taken::kChooseAgain;
  }
  result->reason = StopReason::kBackendFailure;
  result->message = "moveAndCapture failed: " + error;
  return Taken::kFailed;
}

// A selection that is not ok: take the best coverage view.
Selection coverageView(const SensingResult&) { return {}; }

// Repeats the best coverage view until `done` says stop; `aim` may choose another view first. Only
// coverage views the backend cannot reach count against view_retries: a refused aimed view is
// followed by the best coverage view.
template <class Done, class Aim>
SensingResult coverageLoop(ViewpointSource& selector, SensingBackend& backend, const SensingParams& params,
                           double min_gain, Done done, Aim aim) {
  SensingResult result;
  int coverage_refused = 0;
  while (true) {
    if (done(&result)) break;
    if (static_cast<int>(result.views.size()) >= params.max_views) {
      result.reason = StopReason::kViewCap;
      result.message = "view cap of " + std::to_string(params.max_views) + " reached";
      break;
    }
    Selection s = aim(result);
    const bool aimed = s.ok;
    if (!aimed) s = selector.selectCoverage(backend.map(), backend.currentJoints());
    if (!s.ok) {
      result.reason = StopReason::kNoUsefulView;
      result.message = s.message;
      break;
    }
    if (s.best.gain < min_gain) {
      result.reason = StopReason::kGainBelowMinimum;
      result.message = "best predicted gain " + std::to_string(static_cast<long>(s.best.gain)) + " < " +
                       std::to_string(static_cast<long>(min_gain)) + " cells";
      break;
    }
    const int unreachable = result.unreachable;
    if (take(selector, backend, s.best, aimed || coverage_refused < params.view_retries, &result) == Taken::kFailed)
      break;
    if (!aimed && result.unreachable > unreachable) ++coverage_refused;
  }
  result.coverage = backend.map().coverage();
  return result;
}

struct RegionContext {
  ViewpointSource& selector;
  SensingBackend& backend;
  const SensingParams& params;
  SensingResult& result;
};

// Returns false when the whole recursion must stop (view cap, backend failure).
bool senseRegion(RegionContext& ctx, const VoxelSet& region, int depth) {
  const WorldModel& map = ctx.backend.map();
  const VoxelSet unobserved = map.cellsInState(CellState::kUnobserved, region);
  if (unobserved.empty() || map.coverage(region) >= ctx.params.coverage_goal) return true;
  if (static_cast<int>(ctx.result.views.size()) >= ctx.params.max_views) {
    ctx.result.reason = StopReason::kViewCap;
    return false;
  }
  const Selection s = ctx.selector.selectRegion(map, unobserved, ctx.backend.currentJoints());
  if (!s.ok) {
    ctx.result.message = s.message;
    return true;  // this branch cannot be helped; its siblings may
  }
  // An unreachable view ends pi_rs like any failure: its caller senses on or plans with what it has.
  if (take(ctx.selector, ctx.backend, s.best, false, &ctx.result) != Taken::kYes) return false;
  const VoxelSet left = ctx.backend.map().cellsInState(CellState::kUnobserved, unobserved);
  // A view that observed none of the cells it was aimed at would be chosen again: stop the branch.
  if (left.size() == unobserved.size() || depth >= ctx.params.max_depth) return true;
  for (const CellCluster& c : clusterCells(map.grid(), left, ctx.params.min_region_cluster))
    if (!senseRegion(ctx, c.cells, depth + 1)) return false;
  return true;
}

}  // namespace

SensingResult runIAS(ViewpointSource& selector, SensingBackend& backend, const SensingParams& params) {
  const auto done = [&](SensingResult* r) {
    if (!backend.targetDetected()) return false;
    r->reason = StopReason::kTargetDetected;
    r->message = "target detected after " + std::to_string(r->views.size()) + " views";
    return true;
  };
  // A view aimed at a glimpse that added none of its points would be chosen again: back to coverage
  // until a view adds some. One the arm could not reach ends the aiming: views near the target lie
  // deep in the cabinet, where the next aimed view is as hard to route to.
  size_t points_at_last_aim = 0;
  size_t views_at_last_aim = 0;
  bool aimed = false, aim_refused = false;
  const auto aim = [&](const SensingResult& r) {
    if (aimed && r.views.size() == views_at_last_aim) aim_refused = true;
    aimed = false;
    const WorldModel& map = backend.map();
    if (!params.aim_at_glimpses || aim_refused || map.glimpses.empty()) return coverageView(r);
    size_t points = 0;
    VoxelSet around;
    for (const auto& g : map.glimpses) {
      points += g.num_points;
      around = around.unionWith(map.objectCells(g.model, params.glimpse_margin));
    }
    if (points <= points_at_last_aim) return coverageView(r);
    const VoxelSet unobserved = map.cellsInState(CellState::kUnobserved, around);
    if (unobserved.empty()) return coverageView(r);
    Selection s = selector.selectRegion(map, unobserved, backend.currentJoints());
    if (!s.ok || s.best.gain <= 0) return coverageView(r);
    points_at_last_aim = points;
    views_at_last_aim = r.views.size();
    aimed = true;
    return s;
  };
  return coverageLoop(selector, backend, params, 0.0, done, aim);
}

SensingResult runDIAS(ViewpointSource& selector, SensingBackend& backend, const SensingParams& params) {
  return coverageLoop(selector, backend, params, params.min_gain, [&](SensingResult* r) {
    const double c = backend.map().coverage();
    if (c < params.coverage_goal) return false;
    r->reason = StopReason::kCoverageReached;
    r->message = "coverage " + std::to_string(c) + " >= " + std::to_string(params.coverage_goal);
    return true;
  }, coverageView);
}

SensingResult regionSensing(ViewpointSource& selector, SensingBackend& backend, const VoxelSet& region,
                            const SensingParams& params) {
  SensingResult result;
  RegionContext ctx{selector, backend, params, result};
  const bool completed = senseRegion(ctx, region, 0);
  result.coverage = backend.map().coverage(region);
  if (completed) {
    result.reason = result.coverage >= params.coverage_goal ? StopReason::kCoverageReached : StopReason::kNoUsefulView;
    if (result.reason == StopReason::kCoverageReached || result.message.empty())
      result.message = "region coverage " + std::to_string(result.coverage) + " after " +
                       std::to_string(result.views.size()) + " views";
  } else if (result.reason == StopReason::kViewCap) {
    result.message = "view cap of " + std::to_string(params.max_views) + " reached";
  }
  return result;
}

}  // namespace viewpoint_selection

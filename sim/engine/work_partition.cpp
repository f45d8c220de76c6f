#include "sim/engine/work_partition.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pushbelt {
namespace {

// Cut points of [0, count) at the running sums of the shares; every thread keeps at least one
// item where there are enough.
std::vector<int> cuts(const std::vector<double>& share, int count) {
  const int threads = int(share.size());
  std::vector<int> c(threads + 1, 0);
  double sum = 0;
  for (int t = 0; t < threads; ++t) {
    sum += share[t];
    c[t + 1] = t + 1 == threads ? count : int(std::lround(sum * count));
  }
  for (int t = 1; t < threads; ++t) {
    const int least = std::min(c[t - 1] + 1, count), most = std::max(count - (threads - t), least);
    c[t] = std::clamp(c[t], least, most);
  }
  return c;
}

void make_cuts(WorkPartition& p, int blocks, int nodes, int layers) {
  p.block_cut = cuts(p.share, blocks);
  p.node_cut = cuts(p.share, nodes);
  p.layer_cut = cuts(p.share, layers);
}

}  // namespace

void reset_partition(WorkPartition& p, int threads, int blocks, int nodes, int layers) {
  p.threads = threads;
  p.share.assign(threads, 1.0 / threads);
  p.clock.assign(threads, ThreadClock{});
  p.steps_timed = 0;
  make_cuts(p, blocks, nodes, layers);
}

void rebalance_partition(WorkPartition& p, int blocks, int nodes, int layers) {
  const int threads = p.threads;
  std::vector<double> speed(threads);
  for (int t = 0; t < threads; ++t) {
    // A thread that did no measurable work keeps its share (no information).
    speed[t] = p.clock[t].busy > 0 ? p.share[t] / p.clock[t].busy : 0.0;
  }
  const double total = std::accumulate(speed.begin(), speed.end(), 0.0);
  if (total > 0 && std::all_of(speed.begin(), speed.end(), [](double s) { return s > 0; })) {
    // Half-way to the balanced shares each time: the busy times are noisy (interrupts, the
    // host), and moving all the way would make the cuts jitter.
    const double floor = 0.25 / threads;
    double sum = 0;
    for (int t = 0; t < threads; ++t) {
      p.share[t] = std::max(floor, 0.5 * p.share[t] + 0.5 * speed[t] / total);
      sum += p.share[t];
    }
    for (double& s : p.share) s /= sum;
    make_cuts(p, blocks, nodes, layers);
  }
  for (ThreadClock& c : p.clock) {
    c.busy_total += c.busy;
    c.busy = 0;
  }
  p.steps_timed = 0;
}

}  // namespace pushbelt

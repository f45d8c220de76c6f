// How the step's loops are shared among threads: each thread takes one contiguous range of the
// blocks, of the ring nodes and of the ring layers, sized to how fast that thread has been.
//
// Every block loop of a step uses the same ranges (and so does every node loop), so a stage may
// read its own block's results of an earlier stage without a barrier. Which thread computes a
// body never changes the result: contacts are computed per contact and gathered per body in a
// fixed order, so any partition gives the same bits.
//
// Why not equal static shares: on a virtual machine the two cores often run at different speeds
// (measured here: one core 20-50 % slower for minutes at a time, from the host's other load), and
// at every barrier the fast thread waits for the slow one. The partition moves work to the faster
// thread from the busy time each thread measured between barriers.
#pragma once

#include <omp.h>

#include <vector>

namespace pushbelt {

struct IndexRange {
  int begin = 0, end = 0;
};

// One thread's timing record, a cache line of its own so the threads never share one.
struct alignas(64) ThreadClock {
  double busy = 0;   // seconds of work since the last rebalance (barrier waits excluded)
  double since = 0;  // when it last left a barrier
  double busy_total = 0;  // seconds of work since the partition was made (for the benchmarks)
};

struct WorkPartition {
  int threads = 0;                // team size the cuts are for (0: not yet made)
  std::vector<double> share;      // each thread's fraction of the work
  std::vector<int> block_cut, node_cut, layer_cut;  // threads + 1 cut points each
  std::vector<ThreadClock> clock;
  long steps_timed = 0;           // steps since the last rebalance
};

// Equal shares for a team of `threads`, over `blocks`, `nodes` and `layers`.
void reset_partition(WorkPartition& p, int threads, int blocks, int nodes, int layers);

// New shares from each thread's busy time over the last steps (speed = share / busy), smoothed
// and bounded so one noisy interval cannot starve a thread; then the cuts. Call between steps.
void rebalance_partition(WorkPartition& p, int blocks, int nodes, int layers);

// The even split of [0, count) for thread `t` of `threads` (the static schedule's).
inline IndexRange even_range(int count, int threads, int t) {
  const long long c = count;
  return {int(c * t / threads), int(c * (t + 1) / threads)};
}

// The calling thread's range: from the partition when it was made for this team, else the even
// split (a stage called outside the step's parallel region runs everything on its one thread).
inline IndexRange my_range(const WorkPartition& p, const std::vector<int>& cut, int count) {
  const int threads = omp_get_num_threads(), t = omp_get_thread_num();
  if (p.threads == threads && int(cut.size()) == threads + 1 && cut.back() == count) return {cut[t], cut[t + 1]};
  return even_range(count, threads, t);
}

// A barrier that keeps the thread's busy time: the wait itself is not work.
inline void timed_barrier(WorkPartition& p) {
  const int t = omp_get_thread_num();
  const bool timed = p.threads == omp_get_num_threads();
  if (timed) p.clock[t].busy += omp_get_wtime() - p.clock[t].since;
#pragma omp barrier
  if (timed) p.clock[t].since = omp_get_wtime();
}

}  // namespace pushbelt

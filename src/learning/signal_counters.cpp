/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "learning/signal_counters.h"

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgc {
namespace {
constexpr double kRenormalizeAbove = 1e150;

/** The orders of the two heaps (kMax: the max-heap): whether key a must sit
 * above key b, and whether it may. */
template <bool kMax>
bool
above(double a, double b)
{
  return kMax ? a > b : a < b;
}
template <bool kMax>
bool
stays(double a, double b)
{
  return kMax ? a >= b : a <= b;
}

/** Moves the entry at pos of an indexed binary heap up to its place:
 * key(entry) is its key, place(pos, entry) writes a slot and its index. */
template <bool kMax, class Entry, class Key, class Place>
void
siftUp(const std::vector<Entry>& heap, std::uint32_t pos, Key key, Place place)
{
  const Entry e = heap[pos];
  const double k = key(e);
  while (pos > 0) {
    const std::uint32_t parent = (pos - 1) / 2;
    if (stays<kMax>(key(heap[parent]), k))
      break;
    place(pos, heap[parent]);
    pos = parent;
  }
  place(pos, e);
}

/** Moves the entry at pos of an indexed binary heap down to its place. */
template <bool kMax, class Entry, class Key, class Place>
void
siftDown(const std::vector<Entry>& heap, std::uint32_t pos, Key key, Place place)
{
  const std::uint32_t n = static_cast<std::uint32_t>(heap.size());
  const Entry e = heap[pos];
  const double k = key(e);
  for (;;) {
    std::uint32_t child = 2 * pos + 1;
    if (child >= n)
      break;
    if (child + 1 < n && above<kMax>(key(heap[child + 1]), key(heap[child])))
      ++child;
    if (stays<kMax>(k, key(heap[child])))
      break;
    place(pos, heap[child]);
    pos = child;
  }
  place(pos, e);
}
} // namespace

void
SignalCounters::reserve(std::size_t capacity)
{
  if (stored_.size() >= capacity)
    return;
  stored_.resize(capacity, 0.0);
  recorded_.resize(capacity, 0.0);
  max_pos_.resize(capacity, kNone);
  min_pos_.resize(capacity, kNone);
}

void
SignalCounters::insert(VertexId v, double value)
{
  reserve(v.idx + 1);
  PCL_SGC_ASSERT(!contains(v));
  stored_[v.idx] = recorded_[v.idx] = value * scale_;
  total_stored_ += stored_[v.idx];
  max_heap_.push_back({stored_[v.idx], v.idx});
  max_pos_[v.idx] = static_cast<std::uint32_t>(max_heap_.size() - 1);
  maxSiftUp(max_pos_[v.idx]);
  min_heap_.push_back(v.idx);
  min_pos_[v.idx] = static_cast<std::uint32_t>(min_heap_.size() - 1);
  minSiftUp(min_pos_[v.idx]);
}

void
SignalCounters::erase(VertexId v)
{
  PCL_SGC_ASSERT(contains(v));
  total_stored_ -= stored_[v.idx];
  const std::uint32_t pmax = max_pos_[v.idx];
  const MaxEntry last_max = max_heap_.back();
  max_heap_.pop_back();
  max_pos_[v.idx] = kNone;
  if (pmax < max_heap_.size()) {
    maxPlace(pmax, last_max);
    maxSiftUp(pmax);
    maxSiftDown(max_pos_[last_max.v]);
  }
  const std::uint32_t pmin = min_pos_[v.idx];
  const std::uint32_t last_min = min_heap_.back();
  min_heap_.pop_back();
  min_pos_[v.idx] = kNone;
  if (pmin < min_heap_.size()) {
    minPlace(pmin, last_min);
    minSiftUp(pmin);
    minSiftDown(min_pos_[last_min]);
  }
}

void
SignalCounters::add(VertexId v, double amount)
{
  const double delta = amount * scale_;
  stored_[v.idx] += delta;
  total_stored_ += delta;
  const std::uint32_t pos = max_pos_[v.idx];
  max_heap_[pos].key = stored_[v.idx];
  maxSiftUp(pos);
}

void
SignalCounters::set(VertexId v, double value)
{
  const double old = stored_[v.idx];
  const double now = value * scale_;
  stored_[v.idx] = now;
  total_stored_ += now - old;
  max_heap_[max_pos_[v.idx]].key = now;
  if (now > old) {
    maxSiftUp(max_pos_[v.idx]);
  }
  else {
    maxSiftDown(max_pos_[v.idx]);
    // The min-heap key only ever lags below the true value; lower it when
    // the new value falls below it.
    if (now < recorded_[v.idx]) {
      recorded_[v.idx] = now;
      minSiftUp(min_pos_[v.idx]);
    }
  }
}

void
SignalCounters::decayAll(double factor)
{
  scale_ /= factor;
  if (scale_ > kRenormalizeAbove)
    renormalize();
}

void
SignalCounters::renormalize()
{
  const double inv = 1.0 / scale_;
  total_stored_ = 0.0;
  for (MaxEntry& e : max_heap_) {
    stored_[e.v] *= inv;
    recorded_[e.v] *= inv;
    e.key = stored_[e.v];
    total_stored_ += e.key;
  }
  scale_ = 1.0;
}

void
SignalCounters::renumber(const std::vector<std::uint32_t>& new_id)
{
  renumber(new_id, false);
}

void
SignalCounters::renumber(const std::vector<std::uint32_t>& new_id,
                         [[maybe_unused]] bool drop_unmapped)
{
  std::vector<std::pair<std::uint32_t, double>> values;
  values.reserve(max_heap_.size());
  for (const MaxEntry& e : max_heap_) {
    PCL_SGC_ASSERT(drop_unmapped || new_id[e.v] != kNone);
    if (new_id[e.v] != kNone)
      values.emplace_back(new_id[e.v], value(VertexId(e.v)));
  }
  *this = SignalCounters();
  std::sort(values.begin(), values.end());
  reserve(values.empty() ? 0 : values.back().first + 1);
  for (const auto& [v, x] : values)
    insert(VertexId(v), x);
}

void
SignalCounters::onVertexRemoved(VertexId v)
{
  if (contains(v))
    erase(v);
}

void
SignalCounters::onCompact(const std::vector<std::uint32_t>& new_id)
{
  renumber(new_id, true);
}

void
SignalCounters::onClear()
{
  *this = SignalCounters();
}

double
SignalCounters::mean() const
{
  if (max_heap_.empty())
    return 0.0;
  return total_stored_ / scale_ / static_cast<double>(max_heap_.size());
}

VertexId
SignalCounters::worst()
{
  PCL_SGC_ASSERT(!min_heap_.empty());
  for (;;) {
    const std::uint32_t top = min_heap_.front();
    if (recorded_[top] >= stored_[top])
      return VertexId(top);
    recorded_[top] = stored_[top];
    minSiftDown(0);
  }
}

void
SignalCounters::maxSiftUp(std::uint32_t pos)
{
  siftUp<true>(max_heap_, pos, maxKey(), maxPlacer());
}

void
SignalCounters::maxSiftDown(std::uint32_t pos)
{
  siftDown<true>(max_heap_, pos, maxKey(), maxPlacer());
}

void
SignalCounters::minSiftUp(std::uint32_t pos)
{
  siftUp<false>(min_heap_, pos, minKey(), minPlacer());
}

void
SignalCounters::minSiftDown(std::uint32_t pos)
{
  siftDown<false>(min_heap_, pos, minKey(), minPlacer());
}

bool
SignalCounters::isConsistent() const
{
  double total = 0.0;
  for (std::uint32_t i = 0; i < max_heap_.size(); ++i) {
    const std::uint32_t v = max_heap_[i].v;
    total += stored_[v];
    if (max_pos_[v] != i || max_heap_[i].key != stored_[v] ||
        (i > 0 && max_heap_[(i - 1) / 2].key < stored_[v]))
      return false;
  }
  for (std::uint32_t i = 0; i < min_heap_.size(); ++i) {
    const std::uint32_t v = min_heap_[i];
    if (min_pos_[v] != i || recorded_[v] > stored_[v] ||
        (i > 0 && recorded_[min_heap_[(i - 1) / 2]] > recorded_[v]))
      return false;
  }
  return std::abs(total - total_stored_) <= 1e-9 * std::abs(total) + 1e-12 * scale_;
}

} // namespace sgc
} // namespace pcl

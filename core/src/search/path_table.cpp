#include "lnslab/search/path_table.hpp"

#include <algorithm>
#include <cassert>
#include <limits>

namespace lnslab {

PathTable::PathTable(int cell_count)
    : pages_((static_cast<std::size_t>(cell_count) + kPageSize - 1) >> kPageShift), cell_count_(cell_count) {}

PathTable::Slot& PathTable::writable_slot(int v) {
    std::vector<Slot>& page = pages_[static_cast<std::size_t>(v) >> kPageShift];
    if (page.empty()) page.resize(kPageSize);
    return page[static_cast<std::size_t>(v) & (kPageSize - 1)];
}

std::int32_t PathTable::allocate_block(int capacity_class) {
    assert(capacity_class < kBlockClasses);
    std::vector<std::int32_t>& free = free_blocks_[static_cast<std::size_t>(capacity_class)];
    if (!free.empty()) {
        const std::int32_t block = free.back();
        free.pop_back();
        return block;
    }
    const std::size_t capacity = static_cast<std::size_t>(kMinBlock) << capacity_class;
    assert(arena_.size() + 1 + capacity <= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()));
    const auto block = static_cast<std::int32_t>(arena_.size() + 1);
    arena_.resize(arena_.size() + 1 + capacity);
    arena_[static_cast<std::size_t>(block) - 1].time = capacity_class;
    return block;
}

void PathTable::free_block(std::int32_t block) {
    free_blocks_[static_cast<std::size_t>(block_class(block))].push_back(block);
}

void PathTable::insert_visit(Slot& s, Visit visit) {
    const bool long_list = s.count >= kInlineVisits;  // where the list lives once this visit is in
    if (s.count == kInlineVisits) {  // the list outgrows the slot: move it to a block
        const std::int32_t block = allocate_block(0);
        std::copy(s.inline_visits, s.inline_visits + kInlineVisits, arena_.data() + block);
        s.overflow = block;
    } else if (long_list) {
        const int capacity_class = block_class(s.overflow);
        if (s.count == (kMinBlock << capacity_class)) {  // the block is full: move to one twice as large
            const std::int32_t block = allocate_block(capacity_class + 1);
            std::copy(long_visits(s), long_visits(s) + s.count, arena_.data() + block);
            free_block(s.overflow);
            s.overflow = block;
        }
    }
    Visit* list = long_list ? long_visits(s) : s.inline_visits;
    // Paths mostly arrive in time order per vertex, so the insertion point is usually the end.
    Visit* end = list + s.count;
    Visit* at = end;
    if (s.count > 0 && end[-1].time > visit.time) {
        at = std::upper_bound(list, end, visit.time, [](int value, const Visit& v) { return value < v.time; });
    }
    std::copy_backward(at, end, end + 1);
    *at = visit;
    ++s.count;
    if (long_list) refresh_sample_times(s, static_cast<int>(at - list), s.count - 1);
}

void PathTable::refresh_sample_times(Slot& s, int changed_from, int old_count) {
    const Visit* list = long_visits(s);
    const int stride = sample_stride(s.count);
    // Samples before the changed position still hold unless the stride changed (or the list has
    // just moved out of the slot, where the samples are new).
    const bool kept = old_count > kInlineVisits && stride == sample_stride(old_count);
    const int first = kept ? (changed_from + stride - 1) / stride : 0;
    for (int i = first; i < kSampleTimes; ++i) s.sample_times[i] = i * stride < s.count ? list[i * stride].time : kForever;
}

void PathTable::erase_visit(Slot& s, int position) {
    if (s.count <= kInlineVisits) {
        std::copy(s.inline_visits + position + 1, s.inline_visits + s.count, s.inline_visits + position);
        --s.count;
        return;
    }
    Visit* list = long_visits(s);
    std::copy(list + position + 1, list + s.count, list + position);
    if (--s.count == kInlineVisits) {  // short again: back into the slot
        std::copy(list, list + kInlineVisits, s.inline_visits);
        free_block(s.overflow);
        s.overflow = -1;
    } else {
        refresh_sample_times(s, position, s.count + 1);
    }
}

void PathTable::insert(int agent, std::span<const std::int32_t> path) {
    if (path.empty()) return;
    const std::size_t last = path.size() - 1;
    moving_steps_ += last;
    time_bound_ = std::max(time_bound_, static_cast<int>(last));
    for (std::size_t t = 0; t < last; ++t) {
        const int time = static_cast<int>(t);
        insert_visit(writable_slot(path[t]), Visit{time, agent});
    }
    Slot& goal = writable_slot(path[last]);
    assert(goal.parked_agent == kNoAgent);
    goal.parked_from = static_cast<int>(last);
    goal.parked_agent = agent;
}

void PathTable::remove(int agent, std::span<const std::int32_t> path) {
    if (path.empty()) return;
    const std::size_t last = path.size() - 1;
    for (std::size_t t = 0; t < last; ++t) {
        const int time = static_cast<int>(t);
        Slot& s = writable_slot(path[t]);
        const Visit* list = visits(s);
        const Visit* end = list + s.count;
        const Visit* it = first_visit_from(s, time);
        while (it != end && it->time == time && it->agent != agent) ++it;
        assert(it != end && it->time == time);
        if (it != end && it->time == time) {
            erase_visit(s, static_cast<int>(it - list));
            --moving_steps_;
        }
    }
    Slot& goal = writable_slot(path[last]);
    if (goal.parked_agent == agent) {
        goal.parked_from = kForever;
        goal.parked_agent = kNoAgent;
    }
}

void PathTable::clear() {
    for (auto& page : pages_) std::fill(page.begin(), page.end(), Slot{});
    arena_.clear();  // keeps its capacity for the paths to come
    for (auto& free : free_blocks_) free.clear();
    moving_steps_ = 0;
    time_bound_ = 0;
}

}  // namespace lnslab

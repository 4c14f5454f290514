#include "lnslab/search/path_table.hpp"

#include <algorithm>
#include <cassert>

namespace lnslab {

PathTable::PathTable(int cell_count)
    : pages_((static_cast<std::size_t>(cell_count) + kPageSize - 1) >> kPageShift), cell_count_(cell_count) {}

PathTable::Slot& PathTable::writable_slot(int v) {
    std::vector<Slot>& page = pages_[static_cast<std::size_t>(v) >> kPageShift];
    if (page.empty()) page.resize(kPageSize);
    return page[static_cast<std::size_t>(v) & (kPageSize - 1)];
}

void PathTable::insert_visit(Slot& s, Visit visit) {
    const bool long_list = s.count >= kInlineVisits;  // where the list lives once this visit is in
    if (s.count == kInlineVisits) {  // the list outgrows the slot: move it to an overflow list
        if (free_overflow_.empty()) {
            free_overflow_.push_back(static_cast<std::int32_t>(overflow_.size()));
            overflow_.emplace_back();
        }
        s.overflow = free_overflow_.back();
        free_overflow_.pop_back();
        overflow_[static_cast<std::size_t>(s.overflow)].assign(s.inline_visits, s.inline_visits + kInlineVisits);
    }
    std::vector<Visit>* overflow = long_list ? &overflow_[static_cast<std::size_t>(s.overflow)] : nullptr;
    Visit* list = long_list ? overflow->data() : s.inline_visits;
    // Paths mostly arrive in time order per vertex, so the insertion point is usually the end.
    Visit* end = list + s.count;
    Visit* at = end;
    if (s.count > 0 && end[-1].time > visit.time) {
        at = std::upper_bound(list, end, visit.time, [](int value, const Visit& v) { return value < v.time; });
    }
    const auto position = at - list;
    ++s.count;
    if (long_list) {
        overflow->insert(overflow->begin() + position, visit);
        refresh_sample_times(s, static_cast<int>(position), s.count - 1);
    } else {
        std::copy_backward(at, end, end + 1);
        *at = visit;
    }
}

void PathTable::refresh_sample_times(Slot& s, int changed_from, int old_count) {
    const Visit* list = overflow_[static_cast<std::size_t>(s.overflow)].data();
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
    std::vector<Visit>& list = overflow_[static_cast<std::size_t>(s.overflow)];
    list.erase(list.begin() + position);
    if (--s.count == kInlineVisits) {  // short again: back into the slot
        std::copy(list.begin(), list.end(), s.inline_visits);
        list.clear();
        free_overflow_.push_back(s.overflow);
        s.overflow = -1;
    } else {
        refresh_sample_times(s, position, s.count + 1);
    }
}

void PathTable::insert(int agent, std::span<const std::int32_t> path) {
    if (path.empty()) return;
    const std::size_t last = path.size() - 1;
    moving_steps_ += last;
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
    for (auto& list : overflow_) list.clear();
    free_overflow_.clear();
    for (std::size_t i = overflow_.size(); i-- > 0;) free_overflow_.push_back(static_cast<std::int32_t>(i));
    moving_steps_ = 0;
}

}  // namespace lnslab

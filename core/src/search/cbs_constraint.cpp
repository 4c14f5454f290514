#include "search/cbs_constraint.hpp"

#include <algorithm>

namespace lnslab {

void AgentConstraints::clear() {
    if (++stamp_ == 0) {  // the stamp wrapped: old marks could read as current
        std::fill(marked_.begin(), marked_.end(), 0);
        stamp_ = 1;
    }
    entries_.clear();
    length_min_ = 0;
    length_max_ = kForever;
    latest_time_ = 0;
}

void AgentConstraints::add(const CbsConstraint& c, int agent) {
    if (c.agent != agent) {
        if (c.kind != CbsConstraintKind::kLengthAtMost) return;
        entries_.push_back({c.vertex, kNoVertex, c.time, true});
    } else if (c.kind == CbsConstraintKind::kVertex) {
        entries_.push_back({c.vertex, kNoVertex, c.time, false});
    } else if (c.kind == CbsConstraintKind::kEdge) {
        entries_.push_back({c.vertex, c.from, c.time, false});
    } else if (c.kind == CbsConstraintKind::kLengthAtMost) {
        length_max_ = std::min(length_max_, static_cast<int>(c.time));
        return;
    } else {
        length_min_ = std::max(length_min_, static_cast<int>(c.time) + 1);
        latest_time_ = std::max(latest_time_, static_cast<int>(c.time) + 1);
        return;
    }
    marked_[static_cast<std::size_t>(c.vertex)] = stamp_;
    latest_time_ = std::max(latest_time_, static_cast<int>(c.time));
}

bool AgentConstraints::find_vertex(int v, int t) const {
    for (const Entry& e : entries_) {
        if (e.vertex == v && e.from == kNoVertex && (e.time == t || (e.from_time_on && t >= e.time))) return true;
    }
    return false;
}

bool AgentConstraints::find_edge(int u, int v, int t) const {
    for (const Entry& e : entries_) {
        if (e.vertex == v && e.from == u && e.time == t) return true;
    }
    return false;
}

int AgentConstraints::holding_time(int goal) const {
    int holding = length_min_;
    if (marked_[static_cast<std::size_t>(goal)] != stamp_) return holding;
    for (const Entry& e : entries_) {
        if (e.vertex != goal || e.from != kNoVertex) continue;
        holding = std::max(holding, e.from_time_on ? kForever : static_cast<int>(e.time) + 1);
    }
    return holding;
}

}  // namespace lnslab

#pragma once
/// @file path_table.hpp
/// The reservation of space-time by the agents' current paths: which agent is at vertex v at time
/// t, where agents park at their goals for good, and the free time intervals of each vertex that
/// SIPP searches over.

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>


namespace lnslab {

/// Sentinel for "no agent".
inline constexpr int kNoAgent = -1;
/// Time step meaning "never" / "unbounded".
inline constexpr int kForever = std::numeric_limits<int>::max();

/// A run of consecutive free time steps [first, last] at one vertex (last may be kForever), with
/// the agents on the vertex just before and just after it: what a planner needs to rule out
/// swaps without further lookups.
struct FreeSpan {
    int first;
    int last;
    int agent_before;  ///< at the vertex at first - 1, or kNoAgent
    int agent_after;   ///< at the vertex at last + 1 (moving or parking), or kNoAgent
    int end_visit;     ///< where the vertex's visit list resumes after the span (for following_free_span)
};

/// Occupancy of (vertex, time) by the stored paths. A path of cost T occupies path[t] at each t < T
/// and parks at path[T] from T on. Normally at most one agent per (vertex, time); stored paths may
/// overlap (a search holding several unresolved paths), in which case the free spans stay exact,
/// occupant() names one of the agents, and FreeSpan's neighbours name one of those present.
/// At most one agent parks on a vertex. Lookups read the vertex's slot (one cache line) and, for a
/// vertex with more than six visits, one stride of its visit list: constant time in practice.
class PathTable {
public:
    /// A table for a grid of `cell_count` cells.
    explicit PathTable(int cell_count = 0);

    /// Records `agent`'s path (trimmed: the last vertex is where it parks). O(path length).
    void insert(int agent, std::span<const std::int32_t> path);
    /// Erases a path previously inserted for `agent` (the same vertices). O(path length).
    void remove(int agent, std::span<const std::int32_t> path);
    /// Erases every path.
    void clear();

    /// The agent at `v` at time `t` (including one parked there), or kNoAgent.
    int occupant(int v, int t) const {
        const Slot& s = slot(v);
        if (t >= s.parked_from) return s.parked_agent;
        return visitor_at(s, t);
    }
    /// occupant() except an agent that has been sitting at its goal `v` since before `t`: the
    /// vertex occupancy the published path tables keep (they record an agent at its goal only at
    /// its arrival).
    int visitor(int v, int t) const {
        const Slot& s = slot(v);
        if (t > s.parked_from) return kNoAgent;
        return t == s.parked_from ? s.parked_agent : visitor_at(s, t);
    }
    /// True when an agent at `from` at time `t` may not be at `to` at `t + 1` (`to == from` is a
    /// wait): `to` is occupied at t+1, or the occupant of `to` at t moves to `from` (a swap).
    bool move_blocked(int from, int to, int t) const {
        if (occupant(to, t + 1) != kNoAgent) return true;
        if (from == to) return false;
        const int other = occupant(to, t);
        return other != kNoAgent && occupant(from, t + 1) == other;
    }
    /// The time from which an agent sits at `v` forever, or kForever.
    int parked_from(int v) const { return slot(v).parked_from; }
    /// The agent parked at `v`, or kNoAgent.
    int parked_agent(int v) const { return slot(v).parked_agent; }
    /// The last time `v` is visited by a moving (not parked) agent, or -1.
    int last_visit(int v) const {
        const Slot& s = slot(v);
        return s.count == 0 ? -1 : visits(s)[s.count - 1].time;
    }

    /// The earliest run of free steps at `v` that contains a step >= `t`, clipped to start at or
    /// after `t`. Returns false when `v` is never free from `t` on.
    bool next_free_span(int v, int t, FreeSpan& out) const;
    /// The run of free steps at `v` after `span` (from next_free_span or this, for the same `v`,
    /// with the table unchanged since), replacing it; false when there is none. Cheaper than
    /// next_free_span(v, span.last + 1, span): it resumes where `span` ended.
    bool following_free_span(int v, FreeSpan& span) const;

    /// Number of (vertex, time) steps held of agents on the move (parking not counted).
    std::size_t entry_count() const { return moving_steps_; }
    /// A time after which no vertex's occupancy changes: the longest path inserted since the last
    /// clear() (removals do not lower it), so a time-expanded search may treat later steps alike.
    int time_bound() const { return time_bound_; }
    /// Number of cells the table covers.
    int cell_count() const { return cell_count_; }

private:
    struct Visit {
        std::int32_t time;
        std::int32_t agent;
    };
    static constexpr int kInlineVisits = 6;
    // Everything a query of one vertex reads, in one cache line: its parking and, while they are
    // few (most vertices), its visits sorted by time; longer lists live in a block of arena_
    // starting at `overflow`.
    struct alignas(64) Slot {
        std::int32_t parked_from = kForever;
        std::int32_t parked_agent = kNoAgent;
        std::int32_t count = 0;
        std::int32_t overflow = -1;
        union {
            Visit inline_visits[kInlineVisits] = {};  // while count <= kInlineVisits
            // Longer lists: the time of every stride-th visit (kSampleTimes samples spread over
            // the list, kForever past its end), so a query reads one or two lines of the list.
            std::int32_t sample_times[2 * kInlineVisits];
        };
    };
    static constexpr int kSampleTimes = 2 * kInlineVisits;
    static int sample_stride(int count) { return (count + kSampleTimes - 1) / kSampleTimes; }
    // Slots come in pages allocated when a path first touches them, so a table's memory follows
    // the cells the paths use, not the map's size; reads of untouched pages see empty_slot_.
    static constexpr int kPageShift = 8;
    static constexpr int kPageSize = 1 << kPageShift;

    const Slot& slot(int v) const {
        const std::vector<Slot>& page = pages_[static_cast<std::size_t>(v) >> kPageShift];
        return page.empty() ? empty_slot_ : page[static_cast<std::size_t>(v) & (kPageSize - 1)];
    }
    Slot& writable_slot(int v);
    const Visit* visits(const Slot& s) const {
        return s.count <= kInlineVisits ? s.inline_visits : arena_.data() + s.overflow;
    }
    Visit* long_visits(const Slot& s) { return arena_.data() + s.overflow; }
    // The first visit with time `t` in `s`'s list (the lowest position among sharers), or kNoAgent.
    int visitor_at(const Slot& s, int t) const {
        const Visit* it = first_visit_from(s, t);
        return it != visits(s) + s.count && it->time == t ? it->agent : kNoAgent;
    }
    const Visit* first_visit_from(const Slot& s, int t) const;
    // The free span starting at or after `t`, `it` being the first visit at or after `t`.
    bool span_from(const Slot& s, const Visit* it, int t, FreeSpan& out) const;
    void insert_visit(Slot& s, Visit visit);
    // Rewrites the samples of an overflowed list of `s` after a change at `changed_from`, when it
    // held `old_count` visits.
    void refresh_sample_times(Slot& s, int changed_from, int old_count);
    void erase_visit(Slot& s, int position);
    // Long lists live in blocks of arena_ whose capacities are kMinBlock << class; the entry just
    // before a block holds its class. One flat array: a query reaches a long list from its slot
    // with no vector header in between (that load was about a fifth of the process's D1 misses,
    // cachegrind). 27 classes reach 8 << 26 visits, past what int32 offsets can address anyway.
    static constexpr int kMinBlock = 8;
    static constexpr int kBlockClasses = 27;
    // The offset in arena_ of a free block of `capacity_class`, growing arena_ if none is free
    // (pointers into arena_ are invalid after this).
    std::int32_t allocate_block(int capacity_class);
    void free_block(std::int32_t block);
    // The size class of `block`, kept in the entry before it.
    int block_class(std::int32_t block) const { return arena_[static_cast<std::size_t>(block) - 1].time; }

    std::vector<std::vector<Slot>> pages_;
    std::vector<Visit> arena_;                                     // the blocks of long visit lists
    std::array<std::vector<std::int32_t>, kBlockClasses> free_blocks_;  // per class, blocks not in use
    Slot empty_slot_;
    int cell_count_ = 0;
    std::size_t moving_steps_ = 0;
    int time_bound_ = 0;
};

// Inline: SIPP asks these at every generated successor.
inline const PathTable::Visit* PathTable::first_visit_from(const Slot& s, int t) const {
    const Visit* it = visits(s);
    if (s.count <= kInlineVisits) {
        // Short lists, and most queries look past the vertex's last visit: scan, don't bisect.
        const Visit* end = it + s.count;
        while (it != end && it->time < t) ++it;
        return it;
    }
    // The samples narrow the search to one stride of the list: below = samples before t. Counted
    // over all twelve, which compiles to a few vector compares and no branch: a binary search's
    // data-dependent branches were a seventh of all mispredicted branches (cachegrind).
    const std::int32_t* samples = s.sample_times;
    int below = 0;
    for (int i = 0; i < kSampleTimes; ++i) below += samples[i] < t ? 1 : 0;
    if (below == 0) return it;
    const int stride = sample_stride(s.count);
    const Visit* end = it + std::min(below * stride, static_cast<int>(s.count));
    it += (below - 1) * stride + 1;
    while (it != end && it->time < t) ++it;
    return it;
}

inline bool PathTable::next_free_span(int v, int t, FreeSpan& out) const {
    const Slot& s = slot(v);
    return span_from(s, first_visit_from(s, t), t, out);
}

inline bool PathTable::following_free_span(int v, FreeSpan& span) const {
    if (span.last == kForever) return false;
    const Slot& s = slot(v);
    return span_from(s, visits(s) + span.end_visit, span.last + 1, span);
}

inline bool PathTable::span_from(const Slot& s, const Visit* it, int t, FreeSpan& out) const {
    const int parked = s.parked_from;
    const Visit* list = visits(s);
    const Visit* end = list + s.count;
    int first = t;
    // Skip a run of occupied steps (several agents may share a step when stored paths overlap).
    while (it != end && it->time <= first) {
        if (it->time == first) ++first;
        ++it;
    }
    if (first >= parked) return false;
    out.first = first;
    out.agent_before = it != list && (it - 1)->time == first - 1 ? (it - 1)->agent : kNoAgent;
    out.end_visit = static_cast<int>(it - list);
    if (it != end && it->time < parked) {
        out.last = it->time - 1;
        out.agent_after = it->agent;
    } else if (parked != kForever) {
        out.last = parked - 1;
        out.agent_after = s.parked_agent;
    } else {
        out.last = kForever;
        out.agent_after = kNoAgent;
    }
    return true;
}

}  // namespace lnslab

#pragma once
/// @file sipp_open_list.hpp
/// SIPP's open list: entries (f, h, arrival, node) popped least first in that lexicographic
/// order, for a search whose f never decreases. Entries of a later f wait unordered in per-f
/// buckets; those of the f being expanded sit in per-h buckets, each a small heap of
/// (arrival, node), with a bitmap of the buckets in use. Searches pop mostly the h just pushed
/// (a dive towards the goal), so a pop costs a bit scan and a few compares, not a heap's log n
/// levels. Buffers are kept across searches.

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace lnslab {

/// Open list of a best-first search with non-decreasing f and a unique (arrival, node) per
/// entry of one (f, h): the pop order is then fully determined, on every platform.
class SippOpenList {
public:
    /// Empties the list for a search whose first entry has f `root_f`.
    void reset(int root_f) {
        for (std::size_t word = 0; word < used_.size(); ++word) {
            for (std::uint64_t bits = used_[word]; bits != 0; bits &= bits - 1) {
                by_h_[word * 64 + static_cast<std::size_t>(std::countr_zero(bits))].clear();
            }
            used_[word] = 0;
        }
        for (std::size_t i = 0; waiting_ > 0 && i < later_.size(); ++i) {  // a search that stopped early
            waiting_ -= later_[i].size();
            later_[i].clear();
        }
        root_f_ = root_f;
        f_ = root_f;
        current_ = 0;
        low_word_ = 0;
    }

    /// True when no entry is stored.
    bool empty() const { return current_ == 0 && waiting_ == 0; }

    /// Adds an entry; `f` must be at least the f of the entries being popped, and `h` a
    /// distance (buckets are indexed by it: never kUnreachable, which Instance rules out).
    void push(int f, int h, int arrival, int node) {
        assert(f >= f_ && h >= 0);
        const std::uint64_t key = static_cast<std::uint64_t>(arrival) << 32 | static_cast<std::uint32_t>(node);
        if (f > f_) {
            const auto bucket = static_cast<std::size_t>(f - root_f_);
            if (bucket >= later_.size()) later_.resize(bucket + 1);
            later_[bucket].push_back({h, key});
            ++waiting_;
            return;
        }
        push_current(h, key);
    }

    /// Removes the least entry, writing its arrival and node; the list must not be empty.
    void pop(int& arrival, int& node) {
        while (current_ == 0) {  // this f is exhausted: the next f's entries become current
            std::vector<Waiting>& next = later_[static_cast<std::size_t>(++f_ - root_f_)];
            for (const Waiting& entry : next) push_current(entry.h, entry.key);
            waiting_ -= next.size();
            next.clear();
        }
        std::size_t word = low_word_;
        while (used_[word] == 0) ++word;
        low_word_ = word;
        const std::size_t h = word * 64 + static_cast<std::size_t>(std::countr_zero(used_[word]));
        std::vector<std::uint64_t>& bucket = by_h_[h];
        std::uint64_t key;
        if (bucket.size() == 1) {
            key = bucket.back();
            bucket.clear();
            used_[word] &= used_[word] - 1;  // h is the word's lowest bit in use
        } else {
            std::pop_heap(bucket.begin(), bucket.end(), std::greater<>());
            key = bucket.back();
            bucket.pop_back();
        }
        --current_;
        arrival = static_cast<int>(key >> 32);
        node = static_cast<int>(key & 0xFFFFFFFFu);
    }

    /// The f of the entry popped last: no entry left in the list has a smaller f.
    int popped_f() const { return f_; }

private:
    struct Waiting {
        int h;
        std::uint64_t key;  // arrival << 32 | node
    };

    void push_current(int h, std::uint64_t key) {
        const auto index = static_cast<std::size_t>(h);
        if (index >= by_h_.size()) {
            by_h_.resize(index + 1);
            used_.resize(index / 64 + 1, 0);
        }
        std::vector<std::uint64_t>& bucket = by_h_[index];
        bucket.push_back(key);
        // Plain integer keys, unique within a search: std::push_heap and std::pop_heap pop them in
        // the same sequence on every library.
        if (bucket.size() > 1) std::push_heap(bucket.begin(), bucket.end(), std::greater<>());
        used_[index / 64] |= std::uint64_t{1} << (index % 64);
        low_word_ = std::min(low_word_, index / 64);
        ++current_;
    }

    std::vector<std::vector<std::uint64_t>> by_h_;  // by_h_[h]: min-heap of the current f's keys
    std::vector<std::uint64_t> used_;               // bit h: by_h_[h] is not empty
    std::size_t low_word_ = 0;                      // no bit is set in the words below
    std::size_t current_ = 0;                       // entries in by_h_
    std::vector<std::vector<Waiting>> later_;       // later_[f - root_f_]: entries waiting for f
    std::size_t waiting_ = 0;                       // entries in later_
    int root_f_ = 0;
    int f_ = 0;                                     // the f being popped
};

}  // namespace lnslab

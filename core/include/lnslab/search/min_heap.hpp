#pragma once
/// @file min_heap.hpp
/// A 4-ary min-heap over a caller-defined strict total order. Standard-library heap algorithms
/// may order ties differently on libstdc++ and libc++; with a total order and this one
/// implementation, every platform pops the same sequence.

#include <cstddef>
#include <utility>
#include <span>
#include <vector>

namespace lnslab {

/// Min-heap of `T` ordered by `Less`, a strict total order (no ties).
template <class T, class Less>
class MinHeap {
public:
    /// True when no item is stored.
    bool empty() const { return items_.empty(); }
    /// Number of stored items.
    std::size_t size() const { return items_.size(); }
    /// Removes all items, keeping the capacity.
    void clear() { items_.clear(); }
    /// Every stored item, in heap order (for scans that rebuild another list from this one).
    std::span<const T> items() const { return items_; }
    /// The least item; heap must not be empty.
    const T& top() const { return items_.front(); }

    /// Adds an item. O(log n).
    void push(const T& item) {
        items_.push_back(item);
        lift(items_.size() - 1, item);
    }

    /// Removes and returns the least item; heap must not be empty. O(log n).
    T pop() {
        T result = items_.front();
        const T moved = items_.back();
        items_.pop_back();
        const std::size_t n = items_.size();
        if (n == 0) return result;
        // Bottom-up: walk the hole down to a leaf along the least children, then lift the moved
        // last item from there. Searches push items no better than the top, so the last item
        // belongs near the bottom, and this saves a compare per level against it.
        std::size_t i = 0;
        for (;;) {
            const std::size_t first = kArity * i + 1;
            if (first >= n) break;
            std::size_t child = first;
            const std::size_t last = first + kArity < n ? first + kArity : n;
            for (std::size_t c = first + 1; c < last; ++c) {
                if (less_(items_[c], items_[child])) child = c;
            }
            items_[i] = items_[child];
            i = child;
        }
        lift(i, moved);
        return result;
    }

private:
    // Puts `item` into the hole at `i`, moving the hole up past the parents it beats.
    void lift(std::size_t i, const T& item) {
        while (i > 0) {
            const std::size_t parent = (i - 1) / kArity;
            if (!less_(item, items_[parent])) break;
            items_[i] = items_[parent];
            i = parent;
        }
        items_[i] = item;
    }

    // Four children per node: half the levels of a binary heap, and siblings share a cache line.
    static constexpr std::size_t kArity = 4;
    std::vector<T> items_;
    Less less_;
};

}  // namespace lnslab

#include "neighborhood/top_delayed.hpp"

#include <algorithm>

namespace lnslab {

void top_delayed_agents(std::span<const int> delays, int k, std::vector<int>& top) {
    top.clear();
    for (int agent = 0; agent < static_cast<int>(delays.size()); ++agent) {
        if (delays[static_cast<std::size_t>(agent)] > 0) top.push_back(agent);
    }
    const auto before = [delays](int a, int b) {  // a ranks above b: a strict total order
        return delays[static_cast<std::size_t>(a)] > delays[static_cast<std::size_t>(b)] ||
               (delays[static_cast<std::size_t>(a)] == delays[static_cast<std::size_t>(b)] && a < b);
    };
    // Selection, then a sort of the k: linear in the agents where inserting each into a sorted
    // list of k took up to 8% of TACKLE's time on empty-32-32 (most agents delayed).
    if (static_cast<int>(top.size()) > k) {
        std::nth_element(top.begin(), top.begin() + k, top.end(), before);
        top.resize(static_cast<std::size_t>(k));
    }
    std::sort(top.begin(), top.end(), before);
}

}  // namespace lnslab

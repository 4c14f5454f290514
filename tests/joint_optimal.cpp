#include "joint_optimal.hpp"

#include <bit>
#include <functional>
#include <queue>
#include <unordered_map>
#include <vector>

namespace lnslab::testing {
namespace {

// A configuration and which agents have finished (parked at their goals for good).
struct Joint {
    std::vector<int> at;
    unsigned finished = 0;
};

std::uint64_t encode(const Joint& j, int cells) {
    std::uint64_t key = j.finished;
    for (const int v : j.at) key = key * static_cast<std::uint64_t>(cells) + static_cast<std::uint64_t>(v);
    return key;
}

}  // namespace

std::int64_t joint_optimal_sum_of_costs(const Instance& instance) {
    // Each step costs one per unfinished agent; an agent standing on its goal may finish, after
    // which it never moves. An agent's cost is then the time it finished.
    const int k = instance.agent_count();
    const int cells = instance.grid().cell_count();
    const unsigned all = (1u << k) - 1;
    Joint start;
    for (int i = 0; i < k; ++i) start.at.push_back(instance.agent(i).start);
    using Entry = std::pair<std::int64_t, std::uint64_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    std::unordered_map<std::uint64_t, std::int64_t> best;
    std::unordered_map<std::uint64_t, Joint> joints;
    const std::uint64_t start_key = encode(start, cells);
    best[start_key] = 0;
    joints[start_key] = start;
    open.push({0, start_key});
    const auto relax = [&](const Joint& j, std::int64_t cost) {
        const std::uint64_t key = encode(j, cells);
        auto it = best.find(key);
        if (it != best.end() && it->second <= cost) return;
        best[key] = cost;
        joints[key] = j;
        open.push({cost, key});
    };
    while (!open.empty()) {
        const auto [cost, key] = open.top();
        open.pop();
        if (best[key] != cost) continue;
        const Joint j = joints[key];
        if (j.finished == all) return cost;
        // Finishing: any unfinished agent on its goal.
        for (int i = 0; i < k; ++i) {
            if ((j.finished >> i & 1u) == 0 && j.at[static_cast<std::size_t>(i)] == instance.agent(i).goal) {
                Joint done = j;
                done.finished |= 1u << i;
                relax(done, cost);
            }
        }
        // One step: every unfinished agent waits or moves; no shared vertex, no swap.
        const int moving = k - std::popcount(j.finished);
        Joint next = j;
        std::function<void(int)> choose = [&](int i) {
            if (i == k) {
                for (int a = 0; a < k; ++a) {
                    for (int b = a + 1; b < k; ++b) {
                        const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
                        if (next.at[ua] == next.at[ub]) return;
                        if (next.at[ua] == j.at[ub] && next.at[ub] == j.at[ua]) return;
                    }
                }
                relax(next, cost + moving);
                return;
            }
            const auto ui = static_cast<std::size_t>(i);
            next.at[ui] = j.at[ui];
            choose(i + 1);
            if (j.finished >> i & 1u) return;
            for (const std::int32_t n : instance.grid().neighbors(j.at[ui])) {
                next.at[ui] = n;
                choose(i + 1);
            }
            next.at[ui] = j.at[ui];
        };
        choose(0);
    }
    return -1;
}

}  // namespace lnslab::testing

#include "lnslab/learn/ranking.hpp"

#include <algorithm>
#include <functional>
#include <numeric>

namespace lnslab {

void grade_improvements(std::span<const double> improvements, std::span<int> grades) {
    if (improvements.empty()) return;
    std::vector<double> sorted(improvements.begin(), improvements.end());
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
    const std::size_t n = sorted.size();
    const double top = sorted[n / 4];
    const double middle = sorted[n / 2];
    for (std::size_t k = 0; k < n; ++k) {
        grades[k] = improvements[k] >= top ? 2 : improvements[k] >= middle ? 1 : 0;
    }
}

void order_by_score(std::span<const double> scores, std::vector<int>& order) {
    order.resize(scores.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [scores](int a, int b) {
        const double sa = scores[static_cast<std::size_t>(a)];
        const double sb = scores[static_cast<std::size_t>(b)];
        return sa > sb || (sa == sb && a < b);
    });
}

int competition_rank(std::span<const double> truth, int k) {
    const double value = truth[static_cast<std::size_t>(k)];
    int rank = 1;
    for (const double t : truth) rank += t > value ? 1 : 0;
    return rank;
}

}  // namespace lnslab

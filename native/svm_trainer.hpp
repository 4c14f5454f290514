#pragma once
// The linear ranking SVM of SVM-LNS, trained with dlib's svm_rank_trainer (native only: the core
// only evaluates the trained weights). Each query is one state's candidates with their relevance
// grades 0..2; the trainer orders every pair of candidates of a query whose grades differ.

#include <memory>
#include <span>
#include <vector>

namespace lnslab::native {

/// Accumulates ranking queries and trains a linear ranking SVM on all of them.
class RankingSvmTrainer {
public:
    /// A trainer for feature vectors of `dimensions` values.
    explicit RankingSvmTrainer(int dimensions);
    ~RankingSvmTrainer();
    RankingSvmTrainer(const RankingSvmTrainer&) = delete;
    RankingSvmTrainer& operator=(const RankingSvmTrainer&) = delete;

    /// Adds one query: `rows` holds grades.size() feature vectors back to back. A query whose
    /// grades are all equal orders nothing and is skipped.
    void add_query(std::span<const double> rows, std::span<const int> grades);

    /// Ordered pairs (a higher-graded candidate over a lower-graded one of its query) so far.
    long long pairs() const { return pairs_; }

    /// Trains on every query added, from scratch: the weights w minimising
    /// 1/2 |w|^2 + C * (hinge loss of each ordered pair, margin 1) / (number of pairs),
    /// to cutting-plane tolerance `epsilon`. All zeros when there is no pair yet.
    std::vector<double> train(double c, double epsilon) const;

private:
    struct Samples;
    int dimensions_;
    std::unique_ptr<Samples> samples_;
    long long pairs_ = 0;
};

}  // namespace lnslab::native

// The native ranking-SVM trainer (dlib): it recovers a planted linear ranking.

#include <gtest/gtest.h>

#include <cmath>

#include "lnslab/base/rng.hpp"
#include "lnslab/learn/ranking.hpp"
#include "lnslab/learn/svm_model.hpp"
#include "svm_trainer.hpp"

namespace lnslab {
namespace {

constexpr int kDimensions = 16;
constexpr int kCandidates = 20;

struct Query {
    std::vector<double> rows;
    std::vector<double> truth;
};

// A state's candidates with uniform features in [0, 1) and truth = planted . features.
Query random_query(const std::vector<double>& planted, Rng& rng) {
    Query q;
    for (int k = 0; k < kCandidates; ++k) {
        for (int d = 0; d < kDimensions; ++d) q.rows.push_back(rng.unit_real());
        q.truth.push_back(svm_score(planted, std::span<const double>(q.rows).subspan(static_cast<std::size_t>(k * kDimensions))));
    }
    return q;
}

TEST(RankingSvmTrainer, RecoversAPlantedLinearRanking) {
    Rng rng(42);
    std::vector<double> planted;
    for (int d = 0; d < kDimensions; ++d) planted.push_back(rng.unit_real() * 2.0 - 1.0);
    native::RankingSvmTrainer trainer(kDimensions);
    EXPECT_EQ(trainer.train(0.1, 0.01), std::vector<double>(kDimensions, 0.0)) << "nothing to order yet";
    for (int i = 0; i < 300; ++i) {
        const Query q = random_query(planted, rng);
        std::vector<int> grades(kCandidates);
        grade_improvements(q.truth, grades);
        trainer.add_query(q.rows, grades);
    }
    // Per query about 5 over 15 and 5 over 10 ordered pairs.
    EXPECT_GT(trainer.pairs(), 300 * 100);
    for (const double c : {0.1, 10.0}) {
        const std::vector<double> w = trainer.train(c, 0.01);
        double dot = 0.0;
        double norm_w = 0.0;
        double norm_p = 0.0;
        for (int d = 0; d < kDimensions; ++d) {
            dot += w[static_cast<std::size_t>(d)] * planted[static_cast<std::size_t>(d)];
            norm_w += w[static_cast<std::size_t>(d)] * w[static_cast<std::size_t>(d)];
            norm_p += planted[static_cast<std::size_t>(d)] * planted[static_cast<std::size_t>(d)];
        }
        EXPECT_GT(dot / std::sqrt(norm_w * norm_p), 0.95) << "C = " << c;
        // On fresh queries the predicted best is nearly always among the true top few.
        double rank_sum = 0.0;
        for (int i = 0; i < 200; ++i) {
            const Query q = random_query(planted, rng);
            std::vector<double> scores;
            for (int k = 0; k < kCandidates; ++k) {
                scores.push_back(svm_score(w, std::span<const double>(q.rows).subspan(static_cast<std::size_t>(k * kDimensions))));
            }
            std::vector<int> order;
            order_by_score(scores, order);
            rank_sum += competition_rank(q.truth, order[0]);
        }
        EXPECT_LT(rank_sum / 200, 2.0) << "C = " << c;
    }
}

}  // namespace
}  // namespace lnslab

#include "svm_trainer.hpp"

#include <dlib/svm.h>

namespace lnslab::native {

using Sample = dlib::matrix<double, 0, 1>;

// Three grades become two of dlib's binary ranking pairs, {2} over {1, 0} and {1} over {0},
// which together order exactly the pairs whose grades differ, each once (as svm_rank does).
struct RankingSvmTrainer::Samples {
    std::vector<dlib::ranking_pair<Sample>> queries;
};

RankingSvmTrainer::RankingSvmTrainer(int dimensions) : dimensions_(dimensions), samples_(std::make_unique<Samples>()) {}

RankingSvmTrainer::~RankingSvmTrainer() = default;

void RankingSvmTrainer::add_query(std::span<const double> rows, std::span<const int> grades) {
    const auto width = static_cast<std::size_t>(dimensions_);
    for (const int level : {2, 1}) {
        dlib::ranking_pair<Sample> pair;
        for (std::size_t k = 0; k < grades.size(); ++k) {
            if (grades[k] > level) continue;  // ordered by the pair of the higher level
            Sample x(dimensions_);
            for (std::size_t d = 0; d < width; ++d) x(static_cast<long>(d)) = rows[k * width + d];
            (grades[k] == level ? pair.relevant : pair.nonrelevant).push_back(std::move(x));
        }
        if (pair.relevant.empty() || pair.nonrelevant.empty()) continue;
        pairs_ += static_cast<long long>(pair.relevant.size() * pair.nonrelevant.size());
        samples_->queries.push_back(std::move(pair));
    }
}

std::vector<double> RankingSvmTrainer::train(double c, double epsilon) const {
    std::vector<double> weights(static_cast<std::size_t>(dimensions_), 0.0);
    if (samples_->queries.empty()) return weights;
    dlib::svm_rank_trainer<dlib::linear_kernel<Sample>> trainer;
    trainer.set_c(c);
    trainer.set_epsilon(epsilon);
    const dlib::decision_function<dlib::linear_kernel<Sample>> f = trainer.train(samples_->queries);
    const Sample& w = f.basis_vectors(0);
    for (long d = 0; d < w.size(); ++d) weights[static_cast<std::size_t>(d)] = w(d);
    return weights;
}

}  // namespace lnslab::native

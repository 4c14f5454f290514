#pragma once
/// @file ranking.hpp
/// Ranking helpers shared by training and inference of the learned strategies: relevance grades
/// from measured improvements, the order of predicted scores and the rank a prediction achieved.

#include <span>
#include <vector>

namespace lnslab {

/// Relevance grades of one state's candidates, as the reference labels them: with the
/// improvements sorted in descending order as s[0] >= s[1] >= ..., and n of them, grade 2 for an
/// improvement >= s[floor(n/4)], else 1 for >= s[floor(n/2)], else 0 (ties take the higher grade,
/// so at least a quarter gets 2). `grades` must be as long as `improvements`.
void grade_improvements(std::span<const double> improvements, std::span<int> grades);

/// Candidate indices by score, highest first, ties by index.
void order_by_score(std::span<const double> scores, std::vector<int>& order);

/// The 1-based competition rank of candidate `k` by `truth` (higher is better): 1 + the number of
/// candidates whose truth is strictly greater.
int competition_rank(std::span<const double> truth, int k);

}  // namespace lnslab

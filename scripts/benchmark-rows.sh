# The six benchmark maps as the learned models are trained and measured on them, sourced by
# the training scripts, scripts/svm-report.sh, scripts/nns-overhead.sh and
# scripts/nns-delay-elimination.sh. Per map:
# unified agents (the medium count), the base strategy and size of the unified setting (the best
# rule-based ones in lnslab's 60 s runs), Huang et al.'s agents for ori-svm (also Yan & Wu's, for
# ori-nns), and the paper's highest agent count.
# shellcheck disable=SC2034  # read by the scripts that source this file
benchmark_rows=(
  "empty-32-32 400 random-walk-prob 8 300 500"
  "random-32-32-20 250 random-walk 8 150 350"
  "warehouse-10-20-10-2-1 250 random-walk 16 100 350"
  "ost003d 400 random-walk-prob 8 100 600"
  "den520d 700 random-walk-prob 8 200 900"
  "Paris_1_256 550 random-walk-prob 8 250 750"
)

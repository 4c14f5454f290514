# The six benchmark maps as the learned models are trained on them, sourced by
# scripts/train-svm-models.sh and scripts/train-nns-models.sh. Per map: unified agents (the
# medium count), the base strategy and size of the unified setting (the best rule-based ones in
# lnslab's 60 s runs), and Huang et al.'s agents for ori-svm.
# shellcheck disable=SC2034  # read by the scripts that source this file
benchmark_rows=(
  "empty-32-32 400 random-walk-prob 8 300"
  "random-32-32-20 250 random-walk 8 150"
  "warehouse-10-20-10-2-1 250 random-walk 16 100"
  "ost003d 400 random-walk-prob 8 100"
  "den520d 700 random-walk-prob 8 200"
  "Paris_1_256 550 random-walk-prob 8 250"
)

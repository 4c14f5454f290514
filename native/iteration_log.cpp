#include "iteration_log.hpp"

#include <cerrno>
#include <cstring>

namespace lnslab::native {

IterationLog::~IterationLog() {
    if (file_ != nullptr) std::fclose(file_);
}

Status IterationLog::open(const std::string& path) {
    path_ = path;
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) return Status::error("cannot write '" + path + "': " + std::strerror(errno));
    std::fputs("iteration,core_time_s,wall_time_s,strategy,neighborhood_size,old_sum_of_costs,new_sum_of_costs,"
               "accepted,selection_us,replan_us,planner_expansions,prediction_us,tries\n",
               file_);
    return Status::ok();
}

void IterationLog::write(const IterationRecord& r) {
    std::fprintf(file_, "%lld,%.6f,%.6f,%.*s,%d,%lld,%lld,%d,%.1f,%.1f,%lld,%.1f,%d\n", static_cast<long long>(r.index),
                 r.core_time, r.wall_time, static_cast<int>(r.strategy.size()), r.strategy.data(), r.neighborhood_size,
                 static_cast<long long>(r.old_sum_of_costs), static_cast<long long>(r.new_sum_of_costs),
                 r.accepted ? 1 : 0, r.selection_us, r.replan_us, static_cast<long long>(r.planner_expansions), r.prediction_us,
                 r.tries);
}

Status IterationLog::close() {
    if (file_ == nullptr) return Status::ok();
    const bool failed = std::ferror(file_) != 0;
    const bool close_failed = std::fclose(file_) != 0;
    file_ = nullptr;
    if (failed || close_failed) return Status::error("cannot write '" + path_ + "': write error");
    return Status::ok();
}

}  // namespace lnslab::native

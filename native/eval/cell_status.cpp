#include "cell_status.hpp"

#include <array>
#include <utility>

namespace lnslab::native {
namespace {

constexpr std::array<std::pair<CellStatus, std::string_view>, 10> kNames = {{
    {CellStatus::kPending, "pending"},
    {CellStatus::kRunning, "running"},
    {CellStatus::kDone, "done"},
    {CellStatus::kFailed, "failed"},
    {CellStatus::kCrashed, "crashed"},
    {CellStatus::kTimeout, "timeout"},
    {CellStatus::kOom, "oom"},
    {CellStatus::kUnsolved, "unsolved"},
    {CellStatus::kNoInitial, "no-initial"},
    {CellStatus::kInterrupted, "interrupted"},
}};

}  // namespace

std::string_view status_name(CellStatus status) {
    for (const auto& [s, name] : kNames) {
        if (s == status) return name;
    }
    return "pending";
}

std::optional<CellStatus> parse_status(std::string_view name) {
    for (const auto& [s, n] : kNames) {
        if (n == name) return s;
    }
    return std::nullopt;
}

bool is_retryable_failure(CellStatus status) {
    return status == CellStatus::kFailed || status == CellStatus::kCrashed || status == CellStatus::kTimeout ||
           status == CellStatus::kOom;
}

}  // namespace lnslab::native

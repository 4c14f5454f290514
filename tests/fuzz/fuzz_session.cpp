// libFuzzer target: a Session on a small instance drawn from the input, with the initial solver,
// strategy, replan solver and acceptance chosen from the registries by input bytes, runs a few
// iterations; every solution it reports passes the validator.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "lnslab/base/clock.hpp"
#include "lnslab/check/validator.hpp"
#include "lnslab/init/initial_solver_registry.hpp"
#include "lnslab/lns/session.hpp"
#include "lnslab/neighborhood/strategy_registry.hpp"
#include "lnslab/replan/replanner_registry.hpp"
#include "test_support.hpp"

namespace {

class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }
    template <class T>
    T pick(std::span<const T> items) { return items[next() % items.size()]; }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace lnslab;
    Bytes in(data, size);
    const int width = 1 + in.next() % 8;
    const int height = 1 + in.next() % 8;
    std::vector<std::uint8_t> cells(static_cast<std::size_t>(width * height));
    for (auto& c : cells) c = in.next() % 4 != 0;  // a quarter blocked, on average
    Grid grid(width, height, cells);
    std::vector<Agent> agents;
    const int wanted = 1 + in.next() % 6;
    for (int i = 0; i < wanted; ++i) {
        const int start = in.next() % (width * height);
        const int goal = in.next() % (width * height);
        agents.push_back({start, goal, 0});
    }
    Result<Instance> instance = Instance::create(std::move(grid), std::move(agents));
    if (!instance.is_ok()) return 0;  // unusable draws are refused with a message, fine

    testing::SteppingClock clock(1e-4);  // time limits end every run
    Session session(clock);
    session.load(std::move(instance).value());
    SessionConfig config;
    config.seed = in.next();
    config.initial_solver = std::string(in.pick(initial_solver_registry()).name);
    config.initial_time_limit = 0.05;
    std::vector<StrategyEntry> strategies;
    for (const StrategyEntry& e : strategy_registry()) {
        if (strategy_available(e, nullptr)) strategies.push_back(e);
    }
    const StrategyEntry strategy = in.pick(std::span<const StrategyEntry>(strategies));
    config.lns.strategy = std::string(strategy.name);
    config.lns.options = testing::strategy_options(strategy, *session.instance());
    config.lns.replanner = std::string(in.pick(replanner_registry()).name);
    config.lns.acceptance = in.next() % 2 == 0 ? Acceptance::kStrict : Acceptance::kNonWorsening;
    config.lns.neighborhood_size = 1 + in.next() % 8;
    config.lns.max_iterations = 20;
    config.lns.time_limit = 1e9;
    if (!session.configure(config).is_ok()) std::abort();
    if (!session.start().is_ok()) return 0;  // no initial solution in time: reported, fine
    if (!validate_solution(*session.instance(), *session.solution()).ok()) std::abort();
    while (session.step(1e9, 5).value().finished == false) {
    }
    if (!validate_solution(*session.instance(), *session.solution()).ok()) std::abort();
    return 0;
}

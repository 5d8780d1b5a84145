// test_seeds.cpp - the promises are the tracker's, not one scene's: every scenario's clean room at two
// more scene seeds (other textures, motion jitter and noise; docs/BENCHMARKS.md, "Other seeds").
#include "e2e.h"

#include <cstdint>
#include <string>

namespace {

class OtherSeed : public ::testing::TestWithParam<std::tuple<std::string, std::uint64_t>> {};

// At seed 1, the default, every clean row holds every promise; at seeds 2 and 3
// (measured at e9190f1) so does every clean row, while hard cases break rows
// there that hold at seed 1 (the hard rows are the table's, not a test's).
TEST_P(OtherSeed, CleanRoomHoldsEveryPromise)
{
    const auto &[scenario, seed] = GetParam();
    hot::e2e::expectAllHold(hot::e2e::runOnce(scenario, "clean", seed));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, OtherSeed,
                         ::testing::Combine(::testing::Values("still", "typing", "strokes", "waving", "walking",
                                                              "crossing", "pointing"),
                                            ::testing::Values(std::uint64_t{2}, std::uint64_t{3})),
                         [](const auto &info) {
                             return std::get<0>(info.param) + "Seed" + std::to_string(std::get<1>(info.param));
                         });

} // namespace

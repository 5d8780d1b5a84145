// test_eval_cli.cpp - hot_eval as a user runs it: the table's columns, several seeds, the summary line.
#include "command_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

// Runs hot_eval with `args`, capturing stdout and stderr.
hot::test::CommandRun runEval(const std::string &args)
{
    const fs::path work = fs::temp_directory_path() /
                          ("hot_test_eval_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(work);
    const hot::test::CommandRun run = hot::test::runCommand(HOT_EVAL_EXE, args, work);
    fs::remove_all(work);
    return run;
}

int lineCount(const std::string &text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

// One row per scenario, variant and seed, each naming its seed; the count of
// rows holding every promise on stderr, out of the table on stdout.
TEST(hotEvalCli, SeveralSeedsGiveOneRowEachWithItsSeed)
{
    const hot::test::CommandRun run = runEval("--quiet --scenarios still --variants clean --seconds 1 --seeds 1,2");
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(lineCount(run.out), 4) << run.out; // header, rule, two rows
    EXPECT_NE(run.out.find("| scenario | variant | seed | frames |"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("| still | clean | 1 | 15 |"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("| still | clean | 2 | 15 |"), std::string::npos) << run.out;
    EXPECT_NE(run.err.find("2 of 2 rows hold every promise, 0 promises broken"), std::string::npos) << run.err;
}

// One seed keeps the columns scripts read: no seed column.
TEST(hotEvalCli, OneSeedHasNoSeedColumn)
{
    const hot::test::CommandRun run = runEval("--quiet --scenarios still --variants clean --seconds 1 --seed 3");
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find("| scenario | variant | frames |"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("| still | clean | 15 |"), std::string::npos) << run.out;
}

TEST(hotEvalCli, SeedAndSeedsTogetherIsAnError)
{
    const hot::test::CommandRun run = runEval("--quiet --scenarios still --seed 1 --seeds 2,3");
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("--seed excludes --seeds"), std::string::npos) << run.err;
}

} // namespace

/**
 * @file SignalTest.cpp
 *
 * SIGINT and SIGTERM as the mcsda program meets them (a process of its own, MCSDA_PROGRAM): every
 * long command ends with 130 or 143, leaves no partial file and the earlier file of that name as
 * it was.
 */

#include "Unit/Apps/Commands/ProgramSupport.h"
#include "Unit/Platform/FileKinds.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>
#include <unistd.h>

using namespace ProgramSupport;

namespace
{
  using FileKinds::namesIn;
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";

  /** Whether the process catches SIGINT and SIGTERM now (its SigCgt mask in /proc). */
  bool catchesSignals(pid_t pid)
  {
    // Before its exec the child still has this process's handlers (a test before may have set some).
    std::error_code error;
    if(std::filesystem::read_symlink("/proc/" + std::to_string(pid) + "/exe", error) == std::filesystem::read_symlink("/proc/self/exe", error))
      return false;
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for(std::string line; std::getline(status, line);)
      if(line.rfind("SigCgt:", 0) == 0)
      {
        const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
        return (mask >> (SIGINT - 1) & 1) && (mask >> (SIGTERM - 1) & 1);
      }
    return false;
  }

  /** Waits until ready() or the process ended; false if it ended (or, as a safety net, still is not ready after two minutes: then it is killed). */
  template<typename Ready>
  bool waitFor(pid_t pid, Ready ready)
  {
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    while(!ready())
    {
      if(waitpid(pid, nullptr, WNOHANG) != 0)
        return false;
      if(std::chrono::steady_clock::now() > giveUp)
      {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
  }

  /** A match with --log over an earlier log, stopped by the signal once its log is begun. */
  void expectMatchLogStopped(int signal, int exitCode)
  {
    const TemporaryFolder folder;
    std::ofstream(folder / "match.log") << "the earlier log";
    const pid_t pid = start({"match", "--duration", "3600", "--log", folder / "match.log", "--config", config, "--quiet"}, "/dev/null", folder / "err.txt");
    ASSERT_TRUE(waitFor(pid, [&] { return std::filesystem::exists(folder / "match.log.part"); })) << contentOf(folder / "err.txt");
    kill(pid, signal);
    EXPECT_EQ(endOf(pid), exitCode) << contentOf(folder / "err.txt");
    EXPECT_EQ(contentOf(folder / "match.log"), "the earlier log");
    EXPECT_EQ(namesIn(folder.root()), (std::vector<std::string>{"err.txt", "match.log"}));
    EXPECT_NE(contentOf(folder / "err.txt").find(signal == SIGTERM ? "(SIGTERM)" : "(SIGINT)"), std::string::npos) << contentOf(folder / "err.txt");
  }

  /** The command (writing OUT, an earlier file) stopped by the signal once it catches signals. */
  void expectStopped(std::vector<std::string> arguments, int signal, int exitCode)
  {
    const TemporaryFolder folder;
    std::ofstream(folder / "out") << "the earlier file";
    for(std::string& argument : arguments)
      if(argument == "OUT")
        argument = folder / "out";
    const pid_t pid = start(arguments, "/dev/null", folder / "err.txt");
    ASSERT_TRUE(waitFor(pid, [&] { return catchesSignals(pid); })) << contentOf(folder / "err.txt");
    kill(pid, signal);
    EXPECT_EQ(endOf(pid), exitCode) << contentOf(folder / "err.txt");
    EXPECT_EQ(contentOf(folder / "out"), "the earlier file");
    EXPECT_EQ(namesIn(folder.root()), (std::vector<std::string>{"err.txt", "out"}));
  }
}

TEST(SignalTest, SigtermDuringMatchLogGives143AndLeavesTheEarlierLog)
{
  expectMatchLogStopped(SIGTERM, 143);
}

TEST(SignalTest, SigintDuringMatchLogGives130AndLeavesTheEarlierLog)
{
  expectMatchLogStopped(SIGINT, 130);
}

TEST(SignalTest, MatchSeriesStops)
{
  expectStopped({"match", "--matches", "40", "--json", "OUT", "--config", config, "--quiet"}, SIGTERM, 143);
  expectStopped({"match", "--matches", "40", "--json", "OUT", "--config", config, "--quiet"}, SIGINT, 130);
}

TEST(SignalTest, CollectStops)
{
  expectStopped({"collect", "--matches", "40", "--out", "OUT", "--config", config, "--quiet"}, SIGTERM, 143);
  expectStopped({"collect", "--matches", "40", "--out", "OUT", "--config", config, "--quiet"}, SIGINT, 130);
}

TEST(SignalTest, EvaluateStops)
{
  const std::string policy = config + "/Policies/mcsdaDefender.cfg";
  expectStopped({"evaluate", policy, "--matches", "40", "--json", "OUT", "--config", config, "--quiet"}, SIGTERM, 143);
  expectStopped({"evaluate", policy, "--matches", "40", "--json", "OUT", "--config", config, "--quiet"}, SIGINT, 130);
}

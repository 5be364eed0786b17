/**
 * @file MatchLogBenchmark.cpp
 *
 * How fast match logs are written and read (Docs/MatchLog.md): a 20-minute match at 30 Hz,
 * 36,000 frames of 10 robots with one event every 10 frames, written to a temporary folder.
 *
 * BM_WriteMatchLog: MatchLogWriter from the first frame to close() (fsync and rename included).
 * BM_ReadMatchLog: MatchLogReader::next() through the whole file (streaming, every CRC checked).
 * BM_ReadMatchLogWhole: MatchLogReader::read() into vectors of frames and events.
 * Each reports the file size (file_MB) and bytes_per_second of the file.
 */

#include "Simulation/Match/MatchLogReader.h"
#include "Simulation/Match/MatchLogWriter.h"
#include "Unit/TemporaryFolder.h"
#include <benchmark/benchmark.h>
#include <cmath>
#include <filesystem>

namespace
{
  namespace fs = std::filesystem;

  constexpr int frameCount = 36000;
  constexpr int robotCount = 10;

  /** The match, made once per process; its log file is removed at exit. */
  struct Match
  {
    Match()
    {
      path = folder.path("match.log");
      header.seed = 42;
      header.scene = "Config/Scenes/Game5vs5.ros2";
      header.configDirectory = "Config";
      header.created = "mcsda match --seed 42";
      for(int i = 0; i < robotCount; ++i)
      {
        MatchLogRobot robot;
        robot.team = static_cast<std::uint8_t>(i / 5);
        robot.number = static_cast<std::uint8_t>(i % 5 + 1);
        robot.name = "robot" + std::to_string(robot.team * 20 + robot.number);
        robot.teamColor = robot.team ? "blue" : "red";
        robot.scenario = "Default";
        header.robots.push_back(robot);
      }
      const char* const skills[] = {"Stand", "WalkToPoint", "GoToBallAndKick", "LookForward", "InterceptBall", "WalkAtRelativeSpeed"};
      for(int f = 0; f < frameCount; ++f)
      {
        MatchLogFrame frame;
        frame.time = static_cast<std::uint32_t>(f * 1000 / 30);
        frame.state = 3;
        frame.timeRemaining = 600000 - static_cast<std::int32_t>(frame.time % 600000);
        frame.ballX = 3000.f * std::sin(0.001f * f);
        frame.ballY = 2000.f * std::cos(0.0013f * f);
        frame.ballVx = 10.f * std::cos(0.001f * f);
        frame.ballVy = -13.f * std::sin(0.0013f * f);
        for(int r = 0; r < robotCount; ++r)
        {
          MatchLogRobotFrame robot;
          robot.x = frame.ballX * 0.5f + 300.f * r;
          robot.y = frame.ballY * 0.3f - 200.f * r;
          robot.rotation = std::sin(0.01f * (f + r));
          robot.phase = 1;
          robot.motion = static_cast<std::uint8_t>((f / 90 + r) % 4);
          robot.activity = static_cast<std::uint8_t>(r % 5);
          robot.headPan = 0.8f * std::sin(0.05f * f);
          robot.skill = skills[(f / 60 + r) % 6];
          frame.robots.push_back(robot);
        }
        frames.push_back(frame);
      }
    }

    void write() const
    {
      MatchLogWriter writer(path, header);
      for(int f = 0; f < frameCount; ++f)
      {
        writer.write(frames[f]);
        if(f % 10 == 0)
        {
          MatchLogEvent event;
          event.time = frames[f].time;
          event.type = static_cast<std::uint8_t>(f % 9);
          event.robot = static_cast<std::int8_t>(f % robotCount);
          event.x = frames[f].ballX;
          event.y = frames[f].ballY;
          writer.write(event);
        }
      }
      const std::uint8_t score[2] = {2, 1};
      writer.close(frames.back().time + 33, score);
    }

    const TemporaryFolder folder;
    std::string path;
    MatchLogHeader header;
    std::vector<MatchLogFrame> frames;
  };

  const Match& match()
  {
    static const Match theMatch;
    return theMatch;
  }

  void report(benchmark::State& state)
  {
    const auto bytes = fs::file_size(match().path);
    state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
  }

  void BM_WriteMatchLog(benchmark::State& state)
  {
    for(auto _ : state)
      match().write();
    report(state);
  }
  BENCHMARK(BM_WriteMatchLog)->Unit(benchmark::kMillisecond)->Repetitions(10)->ReportAggregatesOnly(true);

  void BM_ReadMatchLog(benchmark::State& state)
  {
    match().write();
    for(auto _ : state)
    {
      MatchLogReader reader(match().path);
      std::size_t records = 0;
      while(reader.next() != MatchLogFormat::endRecord)
        ++records;
      benchmark::DoNotOptimize(records);
    }
    report(state);
  }
  BENCHMARK(BM_ReadMatchLog)->Unit(benchmark::kMillisecond)->Repetitions(10)->ReportAggregatesOnly(true);

  void BM_ReadMatchLogWhole(benchmark::State& state)
  {
    match().write();
    for(auto _ : state)
    {
      const MatchLog log = MatchLogReader::read(match().path);
      benchmark::DoNotOptimize(log.frames.data());
    }
    report(state);
  }
  BENCHMARK(BM_ReadMatchLogWhole)->Unit(benchmark::kMillisecond)->Repetitions(10)->ReportAggregatesOnly(true);
}

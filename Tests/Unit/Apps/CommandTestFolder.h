/**
 * @file CommandTestFolder.h
 *
 * A fresh folder per command test (named after the test and the process), removed afterwards.
 */

#pragma once

#include <gtest/gtest.h>
#include <filesystem>
#include <string>
#include <unistd.h>

class CommandTestFolder
{
public:
  CommandTestFolder()
  {
    const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
    folder = std::filesystem::temp_directory_path() / ("mcsdaCommandTest_" + std::to_string(::getpid()) + "_" + test->test_suite_name() + "_" + test->name());
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
  }
  ~CommandTestFolder() { std::filesystem::remove_all(folder); }
  std::string path(const std::string& name) const { return (folder / name).string(); }

  std::filesystem::path folder;
};

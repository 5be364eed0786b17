/**
 * @file ProgramSupport.h
 *
 * Runs the mcsda program (MCSDA_PROGRAM) in a process of its own, for what the test process cannot
 * see of a command: signals, and the commands of the rendering library (match, render).
 */

#pragma once

#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace ProgramSupport
{
  inline std::string contentOf(const std::string& path)
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  /** The program started with the arguments (in the folder cwd, if given), its stdout and stderr into files. */
  inline pid_t start(const std::vector<std::string>& arguments, const std::string& out, const std::string& err, const std::string& cwd = "")
  {
    std::vector<std::string> line = {MCSDA_PROGRAM};
    line.insert(line.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for(std::string& argument : line)
      argv.push_back(argument.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if(pid == 0)
    {
      // Only async-signal-safe calls between fork and exec. The signals as a terminal gives them
      // (a test run in the background inherits SIGINT ignored, which the program would keep).
      signal(SIGINT, SIG_DFL);
      signal(SIGTERM, SIG_DFL);
      const int errFd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int outFd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(errFd, STDERR_FILENO);
      dup2(outFd, STDOUT_FILENO);
      if(!cwd.empty() && chdir(cwd.c_str()) != 0)
        _exit(126);
      execv(argv[0], argv.data());
      _exit(127);
    }
    return pid;
  }

  /** The exit code, or 1000 + the signal that ended it. */
  inline int endOf(pid_t pid)
  {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
  }

  /** Runs the program in the folder to its end; its exit code, what it wrote to stdout and stderr (through files in the folder, removed then). */
  inline int run(const std::vector<std::string>& arguments, const std::string& folder, std::string& out, std::string& err)
  {
    const int code = endOf(start(arguments, folder + "/.out", folder + "/.err", folder));
    out = contentOf(folder + "/.out");
    err = contentOf(folder + "/.err");
    std::remove((folder + "/.out").c_str());
    std::remove((folder + "/.err").c_str());
    return code;
  }
}

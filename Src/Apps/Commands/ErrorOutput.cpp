/**
 * @file Apps/Commands/ErrorOutput.cpp
 */

#include "ErrorOutput.h"
#include "Tools/Messages.h"
#include <iostream>

/** Gathers a line, then hands it on as ErrorOutput::line makes it. */
class ErrorOutput::Lines : public std::streambuf
{
public:
  Lines(const std::string& command, std::streambuf* target) : command(command), target(target) {}

  void flushLine()
  {
    if(pending.empty())
      return;
    const std::string text = ErrorOutput::line(command, pending) + "\n";
    target->sputn(text.data(), static_cast<std::streamsize>(text.size()));
    target->pubsync();
    pending.clear();
  }

protected:
  int_type overflow(int_type c) override
  {
    if(traits_type::eq_int_type(c, traits_type::eof()))
      return traits_type::not_eof(c);
    if(traits_type::to_char_type(c) == '\n')
    {
      if(pending.empty())
        target->sputc('\n');
      flushLine();
    }
    else
      pending += traits_type::to_char_type(c);
    return c;
  }

  std::streamsize xsputn(const char* s, std::streamsize n) override
  {
    for(std::streamsize i = 0; i < n; ++i)
      overflow(traits_type::to_int_type(s[i]));
    return n;
  }

private:
  std::string command;
  std::streambuf* target;
  std::string pending;
};

ErrorOutput::ErrorOutput(const std::string& command) : lines(std::make_unique<Lines>(command, std::cerr.rdbuf())), previous(std::cerr.rdbuf(lines.get())) {}

ErrorOutput::~ErrorOutput()
{
  lines->flushLine();
  std::cerr.rdbuf(previous);
}

std::string ErrorOutput::line(const std::string& command, const std::string& text)
{
  const bool named = text.rfind("mcsda", 0) == 0;
  return (named ? "" : command + ": ") + Messages::cutWords(text);
}

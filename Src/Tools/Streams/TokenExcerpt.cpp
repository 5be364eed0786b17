/**
 * @file Tools/Streams/TokenExcerpt.cpp
 */

#include "TokenExcerpt.h"

std::string tokenExcerpt(const std::string& token)
{
  constexpr std::size_t maxBytes = 80;
  if(token.size() <= maxBytes)
    return token;
  std::size_t cut = maxBytes;
  // Continuation bytes of UTF-8 are 10xxxxxx: step back to the start of the character.
  while(cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xc0) == 0x80)
    --cut;
  return token.substr(0, cut) + "\xe2\x80\xa6 (" + std::to_string(token.size()) + " bytes)";
}

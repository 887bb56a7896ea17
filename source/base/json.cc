#include <intact/base/json.h>

#include <cstdio>

namespace intact
{
  std::string
  json_string(const std::string &text)
  {
    std::string s = "\"";
    for (const char c : text)
      if (c == '"' || c == '\\')
        s.append("\\").push_back(c);
      else if (static_cast<unsigned char>(c) < 0x20)
        {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
          s.append(escaped);
        }
      else
        s.push_back(c);
    return s + "\"";
  }
} // namespace intact

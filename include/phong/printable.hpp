// printable(): control characters as escapes ("\\n", "\\x1b"), for messages that quote text from
// an input file, so that a message stays one line and cannot drive the terminal.
#pragma once

#include <string>
#include <string_view>

namespace phong {

inline std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f)
      out += c;  // bytes >= 0x80 too: UTF-8 stays readable
    else if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (c == '\r')
      out += "\\r";
    else {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return out;
}

}  // namespace phong

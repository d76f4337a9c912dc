#include "scene/gltf_messages.h"

#include <cstdio>

namespace vkphong {

std::string printable(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    // Length of a well-formed UTF-8 sequence starting here (0: not one).
    size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n > 1 && (i + n > s.size() || (n == 2 && c < 0xC2))) n = 0;
    for (size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) n = 0;
    if (n == 1 && (c >= 0x20 && c != 0x7F)) {
      out += char(c);
    } else if (n == 1 && (c == '\n' || c == '\t')) {
      out += ' ';
    } else if (n > 1) {
      out.append(s, i, n);
      i += n;
      continue;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
    ++i;
  }
  return out;
}

std::string one_line(std::string msg) {
  for (char& c : msg)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!msg.empty() && msg.back() == ' ') msg.pop_back();
  if (msg.size() > kMaxDetail) {
    size_t cut = kMaxDetail;
    while (cut > 0 && (static_cast<unsigned char>(msg[cut]) & 0xC0) == 0x80) --cut;  // keep UTF-8 whole
    msg = msg.substr(0, cut) + "...";
  }
  return msg;
}

std::string quoted(const std::string& s) {
  std::string p = printable(s);
  if (p.size() > 80) {
    size_t cut = 80;
    while (cut > 0 && (static_cast<unsigned char>(p[cut]) & 0xC0) == 0x80) --cut;
    p = p.substr(0, cut) + "...";
  }
  return "\"" + p + "\"";
}

}  // namespace vkphong

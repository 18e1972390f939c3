#pragma once
// The one exception family for bad input. It is thrown only at the load/validate boundary,
// never from the step loop; run-time outcomes are values (RobotStatus).

#include <stdexcept>
#include <string>
#include <string_view>

namespace forage {

/// text as one printable line, for messages: '\n', '\r' and '\t' become spaces, every other
/// control byte and DEL becomes \xHH (a key or name holding ESC must not drive the terminal).
inline std::string printable_line(std::string_view text) {
  constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\r' || c == '\t') {
      out += ' ';
    } else if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

class InputError : public std::runtime_error {
 public:
  /// field: the key path of the offending value, e.g. "obstacles[2].radius" ("" if none).
  InputError(std::string field, const std::string& what)
      : std::runtime_error(what), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace forage

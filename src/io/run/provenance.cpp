#include "forage/io/provenance.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <thread>

#include "forage/planning/registry.hpp"
#include "forage/version.hpp"

namespace forage::io {

std::string forage_version() { return FORAGE_VERSION; }

std::string command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string out;
  std::size_t pos = 0;
  while (pos < raw.size()) {
    const std::size_t end = std::min(raw.find('\0', pos), raw.size());
    const std::string arg = raw.substr(pos, end - pos);
    pos = end + 1;
    const bool plain =
        !arg.empty() && arg.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789"
                                              "_./:=,+-@%") == std::string::npos;
    if (!out.empty()) out += ' ';
    if (plain) {
      out += arg;
    } else {
      out += '\'';
      for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
      out += '\'';
    }
  }
  return out;
}

std::string machine_description() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  std::string cpu;
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) cpu = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  }
  const unsigned cores = std::thread::hardware_concurrency();
  return fmt::format("{}, {} cores, {}", host[0] != '\0' ? host : "unknown host", cores,
                     cpu.empty() ? "unknown CPU" : cpu);
}

std::string planner_params_hash(const PlannerConfig& config, const Scale& scale) {
  std::string text = config.name;
  for (const ParamInfo& p : planner_params(config, scale)) text += "\n" + p.key + "=" + param_number(p.value);
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64: offset basis and prime
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

}  // namespace forage::io

#include "emit/lanes_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <regex>
#include <utility>
#include <vector>

namespace nhgen {

std::string on_lanes(std::string body) {
  auto replace_all = [&](const std::string& from, const std::string& to) {
    for (size_t at = 0; (at = body.find(from, at)) != std::string::npos; at += to.size()) body.replace(at, from.size(), to);
  };
  replace_all("const double ", "const V ");
  replace_all("nhgen::", "nhgen::lanes::");
  replace_all("std::", "nhgen::lanes::");
  std::vector<std::string> lines;
  for (size_t at = 0; at < body.size();) {
    const size_t end = body.find('\n', at);
    lines.push_back(body.substr(at, end == std::string::npos ? std::string::npos : end - at));
    at = end == std::string::npos ? body.size() : end + 1;
  }
  // "<indent>const V <temp> = nhgen::lanes::<sin|cos>(<operand>);": the function, the operand
  static const std::regex call(R"(^(\s*)const V (\w+) = nhgen::lanes::(sin|cos)\((\w+)\);$)");
  std::map<std::string, std::pair<int, int>> calls;  // operand -> line of its sin, of its cos (-1: none)
  std::smatch m;
  for (size_t i = 0; i < lines.size(); ++i)
    if (std::regex_match(lines[i], m, call)) {
      auto& p = calls.emplace(m[4].str(), std::make_pair(-1, -1)).first->second;
      (m[3] == "sin" ? p.first : p.second) = static_cast<int>(i);
    }
  for (const auto& [operand, at] : calls) {
    if (at.first < 0 || at.second < 0) continue;
    for (const int i : {at.first, at.second}) {
      std::regex_match(lines[static_cast<size_t>(i)], m, call);
      const std::string read = fmt::format("{}const V {} = sc_{}.{};", m[1].str(), m[2].str(), operand, m[3].str());
      lines[static_cast<size_t>(i)] = i == std::min(at.first, at.second)
                                          ? fmt::format("{}const auto sc_{} = nhgen::lanes::sincos({});\n{}", m[1].str(),
                                                        operand, operand, read)
                                          : read;
    }
  }
  std::string out;
  for (size_t i = 0; i < lines.size(); ++i) out += lines[i] + (i + 1 < lines.size() || body.back() == '\n' ? "\n" : "");
  return out;
}

}  // namespace nhgen

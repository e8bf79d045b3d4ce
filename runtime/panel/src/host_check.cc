// SPDX-License-Identifier: MIT
#include "b720/panel/host_check.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>

namespace b720::panel {
namespace {

bool IsIpLiteral(const std::string& name) {
  in_addr a4{};
  in6_addr a6{};
  if (inet_pton(AF_INET, name.c_str(), &a4) == 1) return true;
  return name.size() > 2 && name.front() == '[' && name.back() == ']' && inet_pton(AF_INET6, name.substr(1, name.size() - 2).c_str(), &a6) == 1;
}

bool IsIpv6(const std::string& address) {
  in6_addr a6{};
  return inet_pton(AF_INET6, address.c_str(), &a6) == 1;
}

}  // namespace

std::string HostName(const std::string& host_header) {
  std::string h = host_header;
  std::transform(h.begin(), h.end(), h.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // The port: digits after the last ':' outside brackets. Anything else after a name (a
  // bracket's tail, a second colon) is kept, and matches no name.
  const auto colon = h.rfind(':');
  const auto close = h.rfind(']');
  if (colon != std::string::npos && (close == std::string::npos || colon > close) &&
      std::all_of(h.begin() + static_cast<long>(colon) + 1, h.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) {
    h.resize(colon);
  }
  if (!h.empty() && h.back() == '.') h.pop_back();
  return h;
}

bool HostAllowed(const std::string& host_header, const std::string& bound, const std::vector<std::string>& allowed) {
  if (host_header.empty()) return true;
  const std::string name = HostName(host_header);
  if (name == "localhost" || IsIpLiteral(name)) return true;
  const std::string b = HostName(IsIpv6(bound) ? "[" + bound + "]" : bound);
  if (!b.empty() && name == b) return true;
  return std::any_of(allowed.begin(), allowed.end(), [&](const std::string& a) { return HostName(a) == name; });
}

bool ListensEverywhere(const std::string& address) { return address == "0.0.0.0" || address == "0" || address == "::" || address == "[::]"; }

std::string PanelUrl(const std::string& address, int port) {
  std::string host = address;
  if (address == "0.0.0.0" || address == "0") host = "127.0.0.1";
  else if (address == "::" || address == "[::]") host = "[::1]";
  else if (IsIpv6(address)) host = "[" + address + "]";
  return "http://" + host + ":" + std::to_string(port) + "/";
}

}  // namespace b720::panel

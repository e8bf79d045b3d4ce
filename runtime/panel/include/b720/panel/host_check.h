// SPDX-License-Identifier: MIT
#pragma once

// Which Host headers the panel answers (DNS rebinding: a page of evil.example whose name is made
// to resolve to this machine reaches the panel as its own origin, and names evil.example in
// Host). Answered in every bind mode: the loopback names, an IP literal (no page can name one
// that is not the address it reached), the address bound, and the names given with
// --panel-allow-host for deliberate network use.

#include <string>
#include <vector>

namespace b720::panel {

/// A host name as compared: lower case, without its port and a trailing dot ("LOCALHOST.:80" is
/// "localhost"; "[::1]:8720" is "[::1]").
[[nodiscard]] std::string HostName(const std::string& host_header);

/// Whether a request naming `host_header` is answered. An empty Host (HTTP/1.0) is: no browser
/// sends one.
[[nodiscard]] bool HostAllowed(const std::string& host_header, const std::string& bound, const std::vector<std::string>& allowed);

/// Whether `address` (as --panel-bind gives it) listens on every address (0.0.0.0, ::, 0).
[[nodiscard]] bool ListensEverywhere(const std::string& address);

/// "http://ADDRESS:PORT/" for a person to open: IPv6 in brackets, a listen-everywhere address as
/// the loopback's.
[[nodiscard]] std::string PanelUrl(const std::string& address, int port);

}  // namespace b720::panel

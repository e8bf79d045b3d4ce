// SPDX-License-Identifier: MIT
#pragma once

// The browser instrument panel's server (b720 fly --panel PORT): the page (embedded in the
// binary), the state stream (Server-Sent Events) and the HTTP JSON API of the pilot's and the
// instructor's commands (docs/panel-protocol.md). cpp-httplib (Debian libcpp-httplib-dev) parses
// the HTTP, http_gate.h holds its connections to account; this file routes and guards: a command
// needs the page's secret, a Host this panel answers (host_check.h), JSON. It listens on
// 127.0.0.1 unless told otherwise.

#include <memory>
#include <string>
#include <vector>

#include "b720/realtime/session.h"

namespace b720::panel {

/// A named reposition point (tables/common/realtime.yaml).
struct RepositionPoint {
  std::string name, description;
  double range_ft, height_ft, keas, flaps_deg;
};
[[nodiscard]] const std::vector<RepositionPoint>& RepositionPoints();

struct PanelOptions {
  std::string address = "127.0.0.1";  ///< --panel-bind: 0.0.0.0, :: or 0 listen on every address
  int port = 0;                        ///< 0: any free port
  std::vector<std::string> allow_hosts;  ///< --panel-allow-host: names answered besides the loopback's and IP literals
};

class PanelServer {
 public:
  /// Binds the address and port and serves from a thread of its own; nullptr with `err` when the
  /// address cannot be bound.
  static std::unique_ptr<PanelServer> Start(realtime::Session* session, const PanelOptions& o, std::string* err);
  ~PanelServer();  ///< stops serving and joins the thread
  int port() const;
  /// The page's address for a person: http://127.0.0.1:P/, http://[::1]:P/.
  const std::string& url() const;
  /// Whether it listens on every address (0.0.0.0, ::, 0): reachable by anyone on the network.
  bool everywhere() const;

 private:
  struct Impl;
  explicit PanelServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace b720::panel

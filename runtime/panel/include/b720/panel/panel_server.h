// SPDX-License-Identifier: MIT
#pragma once

// The browser instrument panel's server (b720 fly --panel PORT): the page (embedded in the
// binary), the state stream (Server-Sent Events) and the HTTP JSON API of the pilot's and the
// instructor's commands (docs/panel-protocol.md). cpp-httplib (Debian libcpp-httplib-dev) does
// the HTTP; this file only routes. It listens on 127.0.0.1 unless told otherwise.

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

class PanelServer {
 public:
  /// Binds `address`:`port` (port 0: any free port) and serves from a thread of its own; nullptr
  /// with `err` when the address cannot be bound.
  static std::unique_ptr<PanelServer> Start(realtime::Session* session, const std::string& address, int port, std::string* err);
  ~PanelServer();  ///< stops serving and joins the thread
  int port() const;

 private:
  struct Impl;
  explicit PanelServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace b720::panel

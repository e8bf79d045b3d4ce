// SPDX-License-Identifier: MIT
#pragma once

// The panel's page, embedded at build time from runtime/panel/src/page/ (cmake/embed_assets.cmake):
// the binary serves it with no files beside it.

#include <cstddef>
#include <vector>

namespace b720::panel {

struct Asset {
  const char* name;  ///< its path below src/page/: "index.html", "main.js", "panel.css"
  const char* mime;
  const unsigned char* data;
  std::size_t size;
};

const std::vector<Asset>& PanelAssets();

}  // namespace b720::panel

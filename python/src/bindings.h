// SPDX-License-Identifier: MIT
#pragma once

// The Python module _b720 (b720/__init__.py wraps it): what its two translation units share.

#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "b720/scenario/scenario.h"

namespace b720::py_module {

/// A scenario loaded by the scenario floor's own loader (a file, or YAML text named `name`);
/// b720.ScenarioError (file, line, column) when it refuses it. The GIL is released while it trims.
std::shared_ptr<const sim::Scenario> Load(const std::string& source, bool is_text, const std::string& name);

/// Raises b720.ScenarioError(text, file, line, column, key, message).
[[noreturn]] void RaiseScenarioError(const std::string& text, const std::string& file, int line, int column, const std::string& key,
                                     const std::string& message);

void BindSimulation(pybind11::module_& m);

}  // namespace b720::py_module

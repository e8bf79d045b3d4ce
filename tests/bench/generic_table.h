// SPDX-License-Identifier: MIT
#pragma once

// The baseline a general-purpose table interpreter would use: an n-D table held in
// std::vectors, loaded from the same YAML at run time, located with std::upper_bound on
// every call and interpolated by a loop over the 2^n corners.

#include <algorithm>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace b720::bench {

class GenericTable {
 public:
  /// Loads entry `id` of `tables_dir/<file>`, resolving `ref:` axes from common/axes.yaml.
  GenericTable(const std::string& tables_dir, const std::string& file, const std::string& id) {
    const YAML::Node shared = YAML::LoadFile(tables_dir + "/common/axes.yaml");
    for (const auto& e : YAML::LoadFile(tables_dir + "/" + file)["entries"]) {
      if (e["id"].as<std::string>() != id) continue;
      for (const auto& a : e["axes"]) {
        std::vector<double> bp;
        if (a["ref"]) {
          // (yaml-cpp Node assignment writes through to the node, so copy out values instead.)
          for (const auto& s : shared["entries"]) {
            if (s["id"].as<std::string>() == a["ref"].as<std::string>()) bp = s["breakpoints"].as<std::vector<double>>();
          }
        } else {
          bp = a["breakpoints"].as<std::vector<double>>();
        }
        axes_.push_back(bp);
      }
      Flatten(e["data"]);
    }
    strides_.assign(axes_.size(), 1);
    for (int k = static_cast<int>(axes_.size()) - 2; k >= 0; --k) strides_[k] = strides_[k + 1] * axes_[k + 1].size();
  }

  /// Clamped multilinear interpolation at x (one value per axis).
  double Eval(const std::vector<double>& x) const {
    const std::size_t n = axes_.size();
    std::vector<std::size_t> idx(n);
    std::vector<double> frac(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto& bp = axes_[k];
      const double v = std::clamp(x[k], bp.front(), bp.back());
      std::size_t i = static_cast<std::size_t>(std::upper_bound(bp.begin(), bp.end(), v) - bp.begin());
      i = std::clamp<std::size_t>(i, 1, bp.size() - 1) - 1;
      idx[k] = i;
      frac[k] = (v - bp[i]) / (bp[i + 1] - bp[i]);
    }
    double sum = 0.0;
    for (std::size_t corner = 0; corner < (std::size_t{1} << n); ++corner) {
      double w = 1.0;
      std::size_t off = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const bool hi = (corner >> k) & 1u;
        w *= hi ? frac[k] : 1.0 - frac[k];
        off += (idx[k] + (hi ? 1 : 0)) * strides_[k];
      }
      sum += w * data_[off];
    }
    return sum;
  }

 private:
  void Flatten(const YAML::Node& n) {
    if (n.IsSequence()) {
      for (const auto& c : n) Flatten(c);
    } else {
      data_.push_back(n.as<double>());
    }
  }
  std::vector<std::vector<double>> axes_;
  std::vector<double> data_;
  std::vector<std::size_t> strides_;
};

}  // namespace b720::bench

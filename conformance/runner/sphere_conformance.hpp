// conformance/runner/sphere_conformance.hpp — measures every ray–sphere method against the exact
// oracle on the case families of docs/conformance.md.
#pragma once

#include <string>
#include <vector>

#include "results.hpp"

namespace rayproof::conformance {

/// Family base sizes at scale 1 (the full report): far_tiny 400k, grazing 200k, surface 200k,
/// random 300k, degenerate 20k per precision; flake levels 1-5 at flake_width².
Results run_sphere_conformance(const Options& options);

/// The method names, in chart order.
const std::vector<std::string>& sphere_method_names();

} // namespace rayproof::conformance

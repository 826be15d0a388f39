// conformance/runner/contracts.hpp — the declared numerics contract of every method,
// as checks over the measured rows. docs/conformance.md states the same contracts in prose;
// keep the two in step.
#pragma once

#include <string>
#include <vector>

#include "results.hpp"

namespace rayproof::conformance {

struct ContractCheck {
    std::string contract; // e.g. "exact classification"
    std::string method, precision, family;
    bool passed = true;
    std::string detail;
};

/// Evaluates every declared contract (and the harness sanity expectations) over the rows.
std::vector<ContractCheck> check_contracts(const Results& results);

/// True when every check passed.
bool all_passed(const std::vector<ContractCheck>& checks);

} // namespace rayproof::conformance

// conformance/runner/output.hpp — the table on screen, conformance.json / .csv, the contract
// report, the stability CSV and the error-image data.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "contracts.hpp"
#include "results.hpp"

namespace rayproof::conformance {

/// Fixed-width table of every row, grouped by family.
void print_table(std::ostream& os, const Results& results);
/// The watertightness table of the mesh families: holes, touch misses and duplicate hits per
/// method × precision × mesh × aim (vertex/edge), with holes per million rays.
void print_watertightness(std::ostream& os, const Results& results);
/// Failed checks (or a one-line "all N checks passed").
void print_contracts(std::ostream& os, const std::vector<ContractCheck>& checks);

/// conformance.json: an array of records with exactly the fields of Record.
void write_json(const std::string& path, const Results& results);
/// conformance.csv: the same records, one per line, header first.
void write_csv(const std::string& path, const Results& results);
/// contract.json: every check plus the diagnostics of every row.
void write_contract_json(const std::string& path, const Results& results, const std::vector<ContractCheck>& checks);
/// stability.csv: method,precision,log10_ratio_lo,log10_ratio_hi,cases,misclassified,ulp_median,ulp_p99,ulp_max
void write_stability_csv(const std::string& path, const Results& results);
/// watertightness.csv: method,precision,mesh,aim,rays,holes,touch_misses,duplicate_hits,
/// excluded_edge_on,false_hits,wrong_closest,holes_per_million (mesh families only).
void write_watertightness_csv(const std::string& path, const Results& results);
/// cell_mismatch.csv (grid and octree families, issue 5): method,precision,family,structure,n,
/// aimed,rays,mismatched,mismatch_share,skipped,extra,wrong_order,invalid_reported,non_finite_t,
/// contract_breaches,ns_per_ray — n the nominal cells per axis (0 when the family has none).
void write_cell_mismatch_csv(const std::string& path, const Results& results);
/// error_image_<precision>.csv: x,y,oracle_hit,<method>_code,<method>_ulp,... per pixel.
void write_error_images(const std::string& dir, const Results& results);

} // namespace rayproof::conformance

#pragma once

#include <cstdint>
#include <string>

#include "campaign_layout.h"
#include "campaign_spec.h"

namespace slung::experiments::campaign {

struct StatusCounts {
  std::int64_t ok = 0, failed = 0, invalid = 0, missing = 0;
};

StatusCounts CountStatuses(const Layout& layout, std::int64_t runs);

/// Writes DIR/summary.csv and DIR/summary.h5: one row per run with its index,
/// status (ok, failed, invalid, missing), message (the failure or the
/// validation problems), seed, each varied key (arrays flattened as key[i],
/// from 1), and each /summary metric of its file (NaN where the run has
/// none). summary.h5 holds each numeric column as a 1-D float64 dataset named
/// like the CSV column (metrics with their `units`), and `status`, `message`
/// (and any text column) as newline-separated text.
StatusCounts WriteCampaignSummary(const CampaignSpec& spec, const Layout& layout);

}  // namespace slung::experiments::campaign

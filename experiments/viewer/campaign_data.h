#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "json_writer.h"
#include "view_data.h"

namespace slung::experiments {

/// A `--color-by` key that summary.csv has no numeric column for.
class ViewUsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// summary.csv of a campaign directory: a header row, then one row per run.
/// Fields are comma-separated; a field may be double-quoted ("" inside quotes
/// is a quote).
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  /// Index of `column`, or -1.
  int Find(const std::string& column) const;
};
/// Throws ViewInputError naming the file (and line) when it is missing,
/// empty, or a row has a different number of fields than the header.
CsvTable ReadCsv(const std::string& path);

/// Writes the page data of a campaign directory DIR as a JSON object of kind
/// "campaign": for every row of DIR/summary.csv whose run file
/// DIR/runs/NNNNN.h5 (or its .partial) exists, the run's name, its value in
/// column `color_by` (null when empty or not a number) and its decimated
/// payload path (t in s, payload_position in m, F_I). Each run gets
/// max(100, min(max_frames, 20 max_frames / runs)) frames. `value_range` is
/// the min and max of the values. Throws ViewUsageError when `color_by` is not
/// a column or has no numeric value, ViewInputError for a bad directory.
/// `skipped` receives the runs listed without a run file.
void WriteCampaignData(const std::string& dir, const std::string& color_by,
                       std::size_t max_frames, JsonWriter* json, std::vector<std::string>* skipped);

}  // namespace slung::experiments

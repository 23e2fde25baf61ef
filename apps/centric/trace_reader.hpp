// Reading trace.csv back (trace_csv.hpp has the format): every row expanded to one value per
// column, a body's pose carried on through the rows where it did not move, so that each column
// has one value per sample: "t", "<robot>.<joint>", "<body>.x" .. "<body>.qz" and, for a body
// of the timeline, "<body>.present" (1 while it is in the cell).
#pragma once

#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace centric::app {

struct TraceTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  // per column, one value per row

  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
  /// The column's values; centric::Error naming the column if there is none.
  const std::vector<double>& column(std::string_view name) const;
};

/// The trace in `in`; centric::Error naming `source`, the line and what is wrong with it.
TraceTable read_trace_csv(std::istream& in, const std::string& source);

/// The file at `path`.
TraceTable read_trace_csv(const std::string& path);

}  // namespace centric::app

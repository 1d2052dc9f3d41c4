// A benchmark's result table: named columns and rows of cells (a number, a text, or empty),
// and the device stamp that goes with it. Written as Markdown, CSV and JSON by
// bench_output.h; the plotting script reads the CSV.
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace frep {

// Empty, a real number (non-finite ones allowed), an integer or a text.
using Cell = std::variant<std::monostate, double, long long, std::string>;

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;

  // Appends a row; throws std::logic_error when its width is not the columns'.
  void add(std::vector<Cell> row);
  // The index of a column; throws std::logic_error for an unknown name.
  size_t column(const std::string& name) const;
};

// Where and when the figures were measured: (key, value) pairs in a fixed order (GL_RENDERER,
// GL_VERSION, CPU model and threads, Embree version, commit, date, resolution, ...).
struct DeviceStamp {
  std::vector<std::pair<std::string, std::string>> fields;
  void set(const std::string& key, const std::string& value);
};

// A cell as the Markdown and CSV files show it: numbers with 4 (md) or 6 (csv) significant
// digits, "inf"/"nan" for non-finite values, "" for an empty cell.
std::string formatCell(const Cell& c, int digits);

}  // namespace frep

// The benchmark writers: one table as NAME.md (title, device stamp, notes, the table), NAME.csv
// (a header row, then one line per row) and NAME.json (the stamp and the rows as objects keyed
// by column). Each file is written whole or not at all.
#pragma once

#include <string>

#include "app/bench_table.h"

namespace frep {

struct TableText {
  std::string title;  // the Markdown heading
  std::string notes;  // Markdown text between the stamp and the table ("" for none)
};

// Writes DIR/NAME.md, DIR/NAME.csv and DIR/NAME.json (DIR is created). Throws AppError.
void writeTableFiles(const Table& t, const DeviceStamp& stamp, const TableText& text,
                     const std::string& dir, const std::string& name);

std::string markdownTable(const Table& t);
std::string csvText(const Table& t);
std::string jsonText(const Table& t, const DeviceStamp& stamp, const std::string& name);

// Writes text to path through a temporary file and a rename. Throws AppError.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace frep

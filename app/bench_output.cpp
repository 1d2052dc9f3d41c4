// The Markdown, CSV and JSON writers of the benchmark tables (JSON through nlohmann-json).
#include "app/bench_output.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/app_error.h"
#include "image/atomic_file.h"
#include "image/image_io.h"

namespace frep {

void Table::add(std::vector<Cell> row) {
  if (row.size() != columns.size())
    throw std::logic_error("table row of " + std::to_string(row.size()) + " cells, " +
                           std::to_string(columns.size()) + " columns");
  rows.push_back(std::move(row));
}

size_t Table::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw std::logic_error("no column '" + name + "'");
}

void DeviceStamp::set(const std::string& key, const std::string& value) {
  for (auto& [k, v] : fields)
    if (k == key) {
      v = value;
      return;
    }
  fields.emplace_back(key, value);
}

std::string formatCell(const Cell& c, int digits) {
  if (const double* d = std::get_if<double>(&c)) {
    if (std::isnan(*d)) return "nan";
    if (std::isinf(*d)) return *d > 0 ? "inf" : "-inf";
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, *d);
    return b;
  }
  if (const long long* i = std::get_if<long long>(&c)) return std::to_string(*i);
  if (const std::string* s = std::get_if<std::string>(&c)) return *s;
  return "";
}

std::string markdownTable(const Table& t) {
  std::ostringstream o;
  o << "|";
  for (const std::string& c : t.columns) o << " " << c << " |";
  o << "\n|";
  for (size_t i = 0; i < t.columns.size(); ++i) o << "---|";
  o << "\n";
  for (const auto& row : t.rows) {
    o << "|";
    for (const Cell& c : row) {
      std::string s = formatCell(c, 4);
      for (char& ch : s)
        if (ch == '|' || ch == '\n') ch = ch == '|' ? '/' : ' ';
      o << " " << s << " |";
    }
    o << "\n";
  }
  return o.str();
}

namespace {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

nlohmann::json jsonCell(const Cell& c) {
  if (const double* d = std::get_if<double>(&c))
    return std::isfinite(*d) ? nlohmann::json(*d) : nlohmann::json(formatCell(c, 6));
  if (const long long* i = std::get_if<long long>(&c)) return *i;
  if (const std::string* s = std::get_if<std::string>(&c)) return *s;
  return nullptr;
}

}  // namespace

std::string csvText(const Table& t) {
  std::ostringstream o;
  for (size_t i = 0; i < t.columns.size(); ++i) o << (i ? "," : "") << csvField(t.columns[i]);
  o << "\n";
  for (const auto& row : t.rows) {
    for (size_t i = 0; i < row.size(); ++i) o << (i ? "," : "") << csvField(formatCell(row[i], 6));
    o << "\n";
  }
  return o.str();
}

std::string jsonText(const Table& t, const DeviceStamp& stamp, const std::string& name) {
  nlohmann::ordered_json j;
  j["benchmark"] = name;
  nlohmann::ordered_json dev = nlohmann::ordered_json::object();
  for (const auto& [k, v] : stamp.fields) dev[k] = v;
  j["device"] = dev;
  j["columns"] = t.columns;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : t.rows) {
    nlohmann::ordered_json r = nlohmann::ordered_json::object();
    for (size_t i = 0; i < row.size(); ++i) r[t.columns[i]] = jsonCell(row[i]);
    rows.push_back(r);
  }
  j["rows"] = rows;
  return j.dump(1) + "\n";
}

void writeTextFile(const std::string& path, const std::string& text) {
  try {
    AtomicFile out(path);
    {
      std::ofstream f(out.tempPath(), std::ios::binary);
      f << text;
      if (!f.flush()) throw AppError("cannot write " + path);
    }
    out.commit();
  } catch (const ImageError& e) {
    throw AppError(e.what());
  }
}

void writeTableFiles(const Table& t, const DeviceStamp& stamp, const TableText& text,
                     const std::string& dir, const std::string& name) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw AppError("cannot create folder '" + dir + "': " + ec.message());
  std::ostringstream md;
  md << "# " << text.title << "\n\n";
  for (const auto& [k, v] : stamp.fields) md << "- " << k << ": " << v << "\n";
  md << "\n";
  if (!text.notes.empty()) md << text.notes << "\n\n";
  md << markdownTable(t);
  std::string base = (std::filesystem::path(dir) / name).string();
  writeTextFile(base + ".md", md.str());
  writeTextFile(base + ".csv", csvText(t));
  writeTextFile(base + ".json", jsonText(t, stamp, name));
}

}  // namespace frep

// Test helper: reads the comma-separated reference tables of ../shared/validation (lines starting
// with '#' are comments; the first other line names the columns).
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/paths.hpp"

namespace moorsim::testing {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::map<std::string, std::string>> rows;

  double number(std::size_t row, const std::string& column) const {
    return std::stod(rows.at(row).at(column));
  }
};

inline CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  CsvTable t;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ','))
      cells.push_back(cell);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < cells.size() && i < t.columns.size(); ++i)
      row[t.columns[i]] = cells[i];
    t.rows.push_back(row);
  }
  return t;
}

/// root/relative. Appended, not std::string(root) + "/" + relative: GCC 12 reports a false
/// -Warray-bounds in that operator+ chain when a test program is compiled with the precompiled
/// header.
inline std::string joined_path(const char* root, const std::string& relative) {
  std::string path(root);
  path += '/';
  path += relative;
  return path;
}
/// Path of a file in ../shared (the folder beside the project root).
inline std::string shared_path(const std::string& relative) {
  return joined_path(shared_dir(), relative);
}
/// Path of a file in the project.
inline std::string source_path(const std::string& relative) {
  return joined_path(source_dir(), relative);
}

}  // namespace moorsim::testing

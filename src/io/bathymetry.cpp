// Reader of gridded seabeds in MoorDyn's SeafloorFile layout:
//   line 1: nx ny
//   line 2: the nx x ticks (ascending), m
//   line 3: the ny y ticks (ascending), m
//   then rows "x y z", one per grid node (z: the seabed height, m, negative below the still-water
//   surface).
// Every node must be given once; errors name the file and the line.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/text.hpp"
#include "moorsim/io.hpp"

namespace moorsim {
namespace {

std::vector<std::string> split_ws(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  std::string token;
  while (in >> token)
    out.push_back(token);
  return out;
}

}  // namespace

std::shared_ptr<const SeabedGrid> read_seabed_grid(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0}, "cannot open the seabed file");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  const auto number = [&](const std::string& text, int line_no, const char* what) {
    double v = 0.0;
    if (detail::parse_number(text, v) != detail::NumberStatus::Ok) {
      throw InputError(
          SourceLocation{path, line_no},
          fmt::format("{}: expected a finite number, got {}", what, detail::quoted(text)));
    }
    return v;
  };
  if (lines.size() < 4) {
    throw InputError(
        SourceLocation{path, static_cast<int>(lines.size())},
        "a seabed file needs a line 'nx ny', the x ticks, the y ticks and the grid rows");
  }
  const auto dims = split_ws(lines[0]);
  if (dims.size() != 2) throw InputError(SourceLocation{path, 1}, "expected 'nx ny' (two counts)");
  const double nxd = number(dims[0], 1, "nx"), nyd = number(dims[1], 1, "ny");
  if (nxd < 2 || nyd < 2 || nxd > 1e5 || nyd > 1e5 || nxd != std::floor(nxd) ||
      nyd != std::floor(nyd)) {
    throw InputError(SourceLocation{path, 1}, "nx and ny must be whole numbers from 2 to 100000");
  }
  const auto nx = static_cast<std::size_t>(nxd), ny = static_cast<std::size_t>(nyd);
  auto grid = std::make_shared<SeabedGrid>();
  const auto ticks = [&](std::size_t row, std::size_t n, std::vector<double>& out,
                         const char* axis) {
    const auto t = split_ws(lines[row]);
    if (t.size() != n) {
      throw InputError(SourceLocation{path, static_cast<int>(row + 1)},
                       fmt::format("expected {} {} ticks, found {}", n, axis, t.size()));
    }
    for (const auto& s : t)
      out.push_back(number(s, static_cast<int>(row + 1), axis));
    for (std::size_t k = 1; k < n; ++k) {
      if (!(out[k] > out[k - 1])) {
        throw InputError(SourceLocation{path, static_cast<int>(row + 1)},
                         fmt::format("the {} ticks must ascend strictly", axis));
      }
    }
  };
  ticks(1, nx, grid->x, "x");
  ticks(2, ny, grid->y, "y");
  grid->z.assign(nx * ny, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t r = 3; r < lines.size(); ++r) {
    const auto f = split_ws(lines[r]);
    if (f.empty()) continue;
    const int no = static_cast<int>(r + 1);
    if (f.size() != 3) throw InputError(SourceLocation{path, no}, "expected 'x y z'");
    const double x = number(f[0], no, "x"), y = number(f[1], no, "y"), z = number(f[2], no, "z");
    const auto find = [&](const std::vector<double>& t, double v) -> std::size_t {
      for (std::size_t k = 0; k < t.size(); ++k) {
        if (std::abs(t[k] - v) <= 1e-9 * (1.0 + std::abs(v))) return k;
      }
      return t.size();
    };
    const std::size_t i = find(grid->x, x), j = find(grid->y, y);
    if (i == nx || j == ny) {
      throw InputError(SourceLocation{path, no},
                       fmt::format("({}, {}) is not a node of the grid", x, y));
    }
    if (z >= 0.0) {
      throw InputError(
          SourceLocation{path, no},
          fmt::format("seabed height {} m is not below the still-water surface (give z < 0)", z));
    }
    grid->z[i * ny + j] = z;
  }
  for (std::size_t k = 0; k < grid->z.size(); ++k) {
    if (std::isnan(grid->z[k])) {
      throw InputError(
          SourceLocation{path, static_cast<int>(lines.size())},
          fmt::format("no height given for the node ({}, {})", grid->x[k / ny], grid->y[k % ny]));
    }
  }
  return grid;
}

}  // namespace moorsim

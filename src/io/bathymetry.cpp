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
#include <limits>
#include <unordered_map>

#include "io/text.hpp"
#include "moorsim/io.hpp"

namespace moorsim {

std::shared_ptr<const SeabedGrid> read_seabed_grid(const std::string& path) {
  std::string text;
  try {
    text = detail::read_text_file(path);
  } catch (const InputError&) {
    throw InputError(SourceLocation{path, 0}, "cannot open the seabed file");
  }
  return parse_seabed_grid(text, path);
}

std::shared_ptr<const SeabedGrid> parse_seabed_grid(std::string_view text,
                                                    const std::string& name) {
  const std::vector<detail::TextLine> lines = detail::split_lines(text, name);
  const auto number = [&](std::string_view token, int line_no, const char* what) {
    double v = 0.0;
    if (detail::parse_number(token, v) != detail::NumberStatus::Ok) {
      throw InputError(
          SourceLocation{name, line_no},
          fmt::format("{}: expected a finite number, got {}", what, detail::quoted(token)));
    }
    return v;
  };
  if (lines.size() < 4) {
    throw InputError(
        SourceLocation{name, static_cast<int>(lines.size())},
        "a seabed file needs a line 'nx ny', the x ticks, the y ticks and the grid rows");
  }
  const auto dims = detail::split_fields(lines[0].text);
  if (dims.size() != 2) throw InputError(SourceLocation{name, 1}, "expected 'nx ny' (two counts)");
  const double nxd = number(dims[0], 1, "nx"), nyd = number(dims[1], 1, "ny");
  if (nxd < 2 || nyd < 2 || nxd > 1e5 || nyd > 1e5 || nxd != std::floor(nxd) ||
      nyd != std::floor(nyd)) {
    throw InputError(SourceLocation{name, 1}, "nx and ny must be whole numbers from 2 to 100000");
  }
  const auto nx = static_cast<std::size_t>(nxd), ny = static_cast<std::size_t>(nyd);
  auto grid = std::make_shared<SeabedGrid>();
  const auto ticks = [&](std::size_t row, std::size_t n, std::vector<double>& out,
                         const char* axis) {
    const auto t = detail::split_fields(lines[row].text);
    if (t.size() != n) {
      throw InputError(SourceLocation{name, static_cast<int>(row + 1)},
                       fmt::format("expected {} {} ticks, found {}", n, axis, t.size()));
    }
    for (const auto& s : t)
      out.push_back(number(s, static_cast<int>(row + 1), axis));
    for (std::size_t k = 1; k < n; ++k) {
      if (!(out[k] > out[k - 1])) {
        throw InputError(SourceLocation{name, static_cast<int>(row + 1)},
                         fmt::format("the {} ticks must ascend strictly", axis));
      }
    }
  };
  ticks(1, nx, grid->x, "x");
  ticks(2, ny, grid->y, "y");
  // Every node needs a row of its own. A grid with more nodes than the file has rows is incomplete;
  // its heights are then kept by node rather than in a dense nx * ny array, which for two
  // 100000-tick rows would ask for 10^10 values before the missing node is found.
  const std::size_t nodes = nx * ny;
  const bool dense = nodes <= lines.size() - 3;
  std::unordered_map<std::size_t, double> sparse;
  if (dense) grid->z.assign(nodes, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t r = 3; r < lines.size(); ++r) {
    const auto f = detail::split_fields(lines[r].text);
    if (f.empty()) continue;
    const int no = lines[r].number;
    if (f.size() != 3) throw InputError(SourceLocation{name, no}, "expected 'x y z'");
    const double x = number(f[0], no, "x"), y = number(f[1], no, "y"), z = number(f[2], no, "z");
    const auto find = [&](const std::vector<double>& t, double v) -> std::size_t {
      for (std::size_t k = 0; k < t.size(); ++k) {
        if (std::abs(t[k] - v) <= 1e-9 * (1.0 + std::abs(v))) return k;
      }
      return t.size();
    };
    const std::size_t i = find(grid->x, x), j = find(grid->y, y);
    if (i == nx || j == ny) {
      throw InputError(SourceLocation{name, no},
                       fmt::format("({}, {}) is not a node of the grid", x, y));
    }
    if (z >= 0.0) {
      throw InputError(
          SourceLocation{name, no},
          fmt::format("seabed height {} m is not below the still-water surface (give z < 0)", z));
    }
    if (dense) {
      grid->z[i * ny + j] = z;
    } else {
      sparse[i * ny + j] = z;
    }
  }
  for (std::size_t k = 0; k < nodes; ++k) {
    if (dense ? std::isnan(grid->z[k]) : !sparse.contains(k)) {
      throw InputError(
          SourceLocation{name, static_cast<int>(lines.size())},
          fmt::format("no height given for the node ({}, {})", grid->x[k / ny], grid->y[k % ny]));
    }
  }
  return grid;
}

}  // namespace moorsim

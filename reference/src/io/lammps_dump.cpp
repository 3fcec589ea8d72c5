#include "granref/io/lammps_dump.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "granref/io/numbers.hpp"

namespace granref {

DumpFrame read_dump_last_frame(std::istream& in, const std::string& src, long long expect_step, std::size_t n_atoms) {
  DumpFrame frame;
  long long step = -1;
  bool any = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      if (!(in >> step)) throw DataFileError(src + ": a TIMESTEP without a number");
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream h(line.substr(11));
      std::vector<std::string> cols;
      for (std::string c; h >> c;) cols.push_back(c);
      frame.clear();
      for (std::size_t i = 0; i < n_atoms; ++i) {
        std::string row;
        if (!std::getline(in, row)) throw DataFileError(fmt::format("{}: step {}: {} of {} atoms", src, step, i, n_atoms));
        std::istringstream r(row);
        for (const auto& c : cols) {
          std::string tok;
          if (!(r >> tok)) throw DataFileError(fmt::format("{}: step {}: a row with too few values: {}", src, step, row));
          const auto v = parse_number(tok);
          if (!v || !std::isfinite(*v))
            throw DataFileError(fmt::format("{}: step {}: '{}' is not a finite number (column {})", src, step, tok, c));
          frame[c].push_back(*v);
        }
      }
      any = true;
    }
  }
  if (!any) throw DataFileError(src + ": no frame in the dump");
  if (step != expect_step)
    throw DataFileError(fmt::format("{}: last frame at step {}, expected {} (did the run stop early?)", src, step, expect_step));
  for (const char* c : {"id", "x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz", "fx", "fy", "fz", "tqx", "tqy", "tqz"})
    if (!frame.count(c)) throw DataFileError(fmt::format("{}: no column {}", src, c));
  return frame;
}

std::vector<PlateRow> read_plate_series(std::istream& in, const std::string& src, long long steps, long long every) {
  if (every < 1) throw DataFileError(src + ": a series every < 1 steps");
  std::vector<PlateRow> out;
  long long expect = every;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream r(line);
    double v[4];
    for (double& x : v) {
      std::string tok;
      const auto num = (r >> tok) ? parse_number(tok) : std::nullopt;
      if (!num || !std::isfinite(*num)) throw DataFileError(fmt::format("{}: '{}' is not a row of four finite numbers", src, line));
      x = *num;
    }
    if (!(std::abs(v[0]) < 9e15)) throw DataFileError(fmt::format("{}: step {} out of range", src, v[0]));
    const long long step = std::llround(v[0]);
    if (step == 0) continue;  // LAMMPS also prints at the run's first step
    if (step != expect) throw DataFileError(fmt::format("{}: a row at step {}, expected step {}", src, step, expect));
    out.push_back({step, v[1], v[2], v[3]});
    expect += every;
  }
  if (expect - every != steps - steps % every)
    throw DataFileError(fmt::format("{}: ends at step {}, expected {} (did the run stop early?)", src, expect - every,
                                    steps - steps % every));
  return out;
}

}  // namespace granref
